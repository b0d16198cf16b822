cfddem_test(unit_grid SOURCES structured_grid_test.cpp DEPS cfddem_grid)
