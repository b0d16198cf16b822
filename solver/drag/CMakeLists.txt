cfddem_module(cfddem_drag SOURCES drag_law.cpp DEPS cfddem_core)
