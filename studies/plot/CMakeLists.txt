cfddem_module(cfddem_plot SOURCES gnuplot.cpp figure_number.cpp DEPS cfddem_core fmt::fmt)
target_compile_definitions(cfddem_plot PRIVATE CFDDEM_GNUPLOT="${CFDDEM_GNUPLOT}")
