cfddem_test(unit_dem
  SOURCES contact_material_test.cpp validate_dem_input_test.cpp bed_file_test.cpp fitted_pour_test.cpp engine_threads_test.cpp
          external_forces_test.cpp contact_query_test.cpp thread_plan_test.cpp contact_law_test.cpp size_distribution_test.cpp
  DEPS cfddem_dem)
