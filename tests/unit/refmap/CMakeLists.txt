cfddem_test(unit_refmap SOURCES domain_advice_test.cpp verdict_test.cpp grid_suggestions_test.cpp
  mesh_advice_test.cpp literature_check_test.cpp thresholds_file_test.cpp DEPS cfddem_refmap)
