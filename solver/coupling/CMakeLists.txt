cfddem_module(cfddem_coupling
  SOURCES coupling_settings.cpp gas_at_cells.cpp fluid_forces.cpp momentum_exchange.cpp coupled_solver.cpp
  DEPS cfddem_dem cfddem_gas cfddem_void_fraction cfddem_interpolation cfddem_drag)
