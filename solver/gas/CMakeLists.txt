cfddem_module(cfddem_gas
  SOURCES gas_properties.cpp thread_chooser.cpp convection_scheme.cpp boundary_set.cpp simple_settings.cpp face_layout.cpp stencil_system.cpp
          bisected_ldlt.cpp unit_triangular_solves.cpp pressure_solver.cpp residual_norm.cpp momentum_assembly.cpp pressure_correction.cpp mass_flow.cpp
          gas_divergence.cpp memory_estimate.cpp parallel_loop.cpp gas_solver.cpp gas_state.cpp
  DEPS cfddem_grid cfddem_core Eigen3::Eigen fmt::fmt)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(cfddem_gas PUBLIC OpenMP::OpenMP_CXX)
endif()
