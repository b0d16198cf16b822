cfddem_test(unit_scene SOURCES scene_test.cpp DEPS cfddem_scene)
target_compile_definitions(unit_scene PRIVATE CFDDEM_SCENES_DIR="${PROJECT_SOURCE_DIR}/solver/scenes")
