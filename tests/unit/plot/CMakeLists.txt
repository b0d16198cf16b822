cfddem_test(unit_plot SOURCES figure_number_test.cpp DEPS cfddem_plot)
