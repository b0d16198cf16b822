cfddem_module(cfddem_void_fraction
  SOURCES sphere_box_overlap.cpp particle_set.cpp cell_weights.cpp exact_overlap.cpp satellite.cpp
          kernel_smoothing.cpp method.cpp particle_mapper.cpp void_fraction_field.cpp random_packing.cpp
  DEPS cfddem_grid fmt::fmt)
# The closed forms never read errno: sqrt compiles to one instruction.
target_compile_options(cfddem_void_fraction PRIVATE -fno-math-errno)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(cfddem_void_fraction PUBLIC OpenMP::OpenMP_CXX)
endif()
