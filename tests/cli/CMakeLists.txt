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
  FAKE_SOLVER_BIN="$<TARGET_FILE:fake_solver>" CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# cfddem run end to end (the small bed, seconds) and through cfddem-study.
if(TARGET cfddem_program)
  cfddem_test(cli_run SOURCES run_cli_test.cpp restart_cli_test.cpp determinism_cli_test.cpp hard_cases_cli_test.cpp state_cli_test.cpp extend_cli_test.cpp
    adaptive_campaign_cli_test.cpp reuse_campaign_cli_test.cpp settle_cli_test.cpp field_average_cli_test.cpp DEPS cfddem_core nlohmann_json::nlohmann_json fmt::fmt)
  add_dependencies(cli_run cfddem_program cfddem_study_program)
  target_compile_definitions(cli_run PRIVATE CFDDEM_BIN="$<TARGET_FILE:cfddem_program>"
    CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>" CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# cfddem-bench coupled's warm-up against the state cfddem run leaves.
if(TARGET cfddem_program AND TARGET cfddem_bench_program)
  cfddem_test(cli_bench SOURCES bench_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
  add_dependencies(cli_bench cfddem_program cfddem_bench_program)
  target_compile_definitions(cli_bench PRIVATE CFDDEM_BIN="$<TARGET_FILE:cfddem_program>"
    CFDDEM_BENCH_BIN="$<TARGET_FILE:cfddem_bench_program>" CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# cfddem-study's SLURM executor without a cluster: --dry-run, refused options, no sbatch.
cfddem_test(cli_study_slurm_dry SOURCES study_slurm_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
add_dependencies(cli_study_slurm_dry cfddem_study_program)
target_compile_definitions(cli_study_slurm_dry PRIVATE CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>")

# cfddem-study through a real one-node SLURM on this machine. The fixture starts the daemons
# (.ci/slurm-up; already running from .ci/run: left alone) and stops only what it started.
# Where they cannot start, the test prints why and exits 77: ctest reports it skipped.
set(CFDDEM_SLURM_DIR "${PROJECT_BINARY_DIR}/slurm" CACHE PATH "state folder of the test cluster of .ci/slurm-up")
add_executable(cli_study_slurm study_slurm_test.cpp)
target_link_libraries(cli_study_slurm PRIVATE Catch2::Catch2 nlohmann_json::nlohmann_json)
target_include_directories(cli_study_slurm PRIVATE ${PROJECT_SOURCE_DIR})
cfddem_warnings(cli_study_slurm)
add_dependencies(cli_study_slurm cfddem_study_program fake_solver)
target_compile_definitions(cli_study_slurm PRIVATE CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>"
  FAKE_SOLVER_BIN="$<TARGET_FILE:fake_solver>")
add_test(NAME slurm_up COMMAND bash ${PROJECT_SOURCE_DIR}/.ci/slurm-up --best-effort --owner ctest)
add_test(NAME slurm_down COMMAND bash ${PROJECT_SOURCE_DIR}/.ci/slurm-down --owner ctest)
add_test(NAME cli_study_slurm COMMAND cli_study_slurm)
set_tests_properties(slurm_up slurm_down cli_study_slurm PROPERTIES
  ENVIRONMENT "CFDDEM_SLURM_DIR=${CFDDEM_SLURM_DIR};SLURM_CONF=${CFDDEM_SLURM_DIR}/slurm.conf" LABELS slurm)
set_tests_properties(slurm_up PROPERTIES FIXTURES_SETUP slurm)
set_tests_properties(slurm_down PROPERTIES FIXTURES_CLEANUP slurm)
set_tests_properties(cli_study_slurm PROPERTIES FIXTURES_REQUIRED slurm SKIP_RETURN_CODE 77 TIMEOUT 240)

# A tiny real campaign, killed and resumed, then cfddem-report on it.
if(TARGET cfddem_program AND TARGET cfddem_report_program)
  cfddem_test(cli_report SOURCES report_cli_test.cpp DEPS nlohmann_json::nlohmann_json)
  add_dependencies(cli_report cfddem_program cfddem_study_program cfddem_report_program cfddem_advise_program)
  target_compile_definitions(cli_report PRIVATE CFDDEM_BIN="$<TARGET_FILE:cfddem_program>"
    CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>" CFDDEM_REPORT_BIN="$<TARGET_FILE:cfddem_report_program>"
    CFDDEM_ADVISE_BIN="$<TARGET_FILE:cfddem_advise_program>" CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Every program over the bad-input corpus tests/corpus/: exit 2, one line naming field and value,
# no crash, nothing written.
if(TARGET cfddem_program AND TARGET cfddem_report_program AND TARGET cfddem_bench_program)
  cfddem_test(cli_corpus SOURCES corpus_test.cpp DEPS nlohmann_json::nlohmann_json)
  add_dependencies(cli_corpus cfddem_program cfddem_study_program cfddem_report_program cfddem_advise_program
    cfddem_bench_program)
  target_compile_definitions(cli_corpus PRIVATE CFDDEM_BIN="$<TARGET_FILE:cfddem_program>"
    CFDDEM_STUDY_BIN="$<TARGET_FILE:cfddem_study_program>" CFDDEM_REPORT_BIN="$<TARGET_FILE:cfddem_report_program>"
    CFDDEM_ADVISE_BIN="$<TARGET_FILE:cfddem_advise_program>" CFDDEM_BENCH_BIN="$<TARGET_FILE:cfddem_bench_program>"
    CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CFDDEM_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/corpus")
endif()
