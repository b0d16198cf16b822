cfddem_test(unit_core SOURCES units_test.cpp csv_test.cpp atomic_output_test.cpp json_object_test.cpp utf8_test.cpp state_archive_test.cpp size_measure_test.cpp quantiles_test.cpp DEPS cfddem_core)
