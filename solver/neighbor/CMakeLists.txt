find_package(OpenMP REQUIRED)
cfddem_module(cfddem_neighbor
  SOURCES cell_list.cpp verlet_list.cpp brute_force_pairs.cpp
  DEPS cfddem_core OpenMP::OpenMP_CXX)
