# Runs the real cfddem-advise binary: exit codes, stdout, files left behind.
cfddem_test(cli_advise SOURCES advise_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_advise cfddem_advise_program)
target_compile_definitions(cli_advise PRIVATE CFDDEM_ADVISE_BIN="$<TARGET_FILE:cfddem_advise_program>"
  CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cfddem-study end to end, with a fake solver standing in for `cfddem run`.
add_executable(fake_solver fake_solver.cpp)
target_link_libraries(fake_solver PRIVATE nlohmann_json::nlohmann_json)
cfddem_test(cli_study SOURCES study_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_study cfddem_study_program fake_solver)
target_compile_definitions(cli_study PRIVATE CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>"
  FAKE_SOLVER_BIN="$<TARGET_FILE:fake_solver>")

# cfddem run end to end (the small bed, seconds) and through cfddem-study.
if(TARGET cfddem_program)
  cfddem_test(cli_run SOURCES run_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
  add_dependencies(cli_run cfddem_program cfddem_study_program)
  target_compile_definitions(cli_run PRIVATE CFDDEM_BIN="$<TARGET_FILE:cfddem_program>"
    CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>" CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
