# Runs the real cfddem-advise binary: exit codes, stdout, files left behind.
cfddem_test(cli_advise SOURCES advise_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_advise cfddem_advise_program)
target_compile_definitions(cli_advise PRIVATE CFDDEM_ADVISE_BIN="$<TARGET_FILE:cfddem_advise_program>"
  CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
