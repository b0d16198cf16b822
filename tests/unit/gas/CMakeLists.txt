cfddem_test(unit_gas
  SOURCES convection_scheme_test.cpp linear_systems_test.cpp bisected_ldlt_test.cpp unit_triangular_solves_test.cpp bad_input_test.cpp divergence_test.cpp degenerate_grid_test.cpp gas_threads_test.cpp residual_norm_test.cpp memory_estimate_test.cpp momentum_faces_test.cpp inlet_window_test.cpp
  DEPS cfddem_gas)
