cfddem_test(unit_drag SOURCES drag_laws_test.cpp drag_regimes_test.cpp syamlal_obrien_test.cpp
            resolved_simulation_laws_test.cpp DEPS cfddem_drag)
