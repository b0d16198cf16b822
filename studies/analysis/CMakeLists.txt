cfddem_module(cfddem_analysis SOURCES critical_ratio.cpp DEPS cfddem_core)
