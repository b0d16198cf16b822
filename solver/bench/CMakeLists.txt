# cfddem-bench: one subcommand per *_bench.cpp file, added by main.cpp (benches.hpp).
cfddem_program(cfddem_bench_program cfddem-bench
  SOURCES main.cpp measure.cpp scaled_bed.cpp dem_bench.cpp voidfraction_bench.cpp gas_bench.cpp coupled_bench.cpp
  DEPS cfddem_solver CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(cfddem_bench_program PRIVATE OpenMP::OpenMP_CXX)
endif()
target_compile_definitions(cfddem_bench_program PRIVATE CFDDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
