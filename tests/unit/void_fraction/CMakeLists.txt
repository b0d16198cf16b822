cfddem_test(unit_void_fraction
  SOURCES arctangent_test.cpp sphere_box_overlap_test.cpp exact_overlap_test.cpp methods_test.cpp kernel_smoothing_test.cpp
  DEPS cfddem_void_fraction)
