cfddem_test(unit_advise SOURCES map_figure_test.cpp map_labels_test.cpp case_advice_test.cpp coarse_grain_test.cpp DEPS cfddem_advise)
target_compile_definitions(unit_advise PRIVATE CFDDEM_OPENFOAM_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures/openfoam")
