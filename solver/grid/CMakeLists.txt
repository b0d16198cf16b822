cfddem_module(cfddem_grid SOURCES structured_grid.cpp DEPS cfddem_core)
