cfddem_test(unit_neighbor SOURCES cell_list_test.cpp verlet_list_test.cpp DEPS cfddem_neighbor)
