cfddem_test(unit_casemesh SOURCES poly_mesh_test.cpp mfix_test.cpp DEPS cfddem_casemesh)
target_compile_definitions(unit_casemesh PRIVATE CFDDEM_OPENFOAM_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures/openfoam"
                                                 CFDDEM_MFIX_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures/mfix")
