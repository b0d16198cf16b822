cfddem_test(unit_drag SOURCES drag_laws_test.cpp drag_regimes_test.cpp DEPS cfddem_drag)
