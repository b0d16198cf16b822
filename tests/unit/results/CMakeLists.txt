cfddem_test(unit_results SOURCES results_test.cpp DEPS cfddem_results)
