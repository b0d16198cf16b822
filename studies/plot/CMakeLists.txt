cfddem_module(cfddem_plot SOURCES gnuplot.cpp DEPS cfddem_core)
target_compile_definitions(cfddem_plot PRIVATE CFDDEM_GNUPLOT="${CFDDEM_GNUPLOT}")
