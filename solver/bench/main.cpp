// cfddem-bench: measured figures of the solver's hot paths (README "Benchmarks"); one benchmark per
// *_bench.cpp file (benches.hpp).
#include <CLI/CLI.hpp>

#include "solver/bench/benches.hpp"
#include "solver/core/program.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem-bench: speed figures of the cfddem solver (medians of repeated runs; --json for records)"};
  cfddem::bench::add_dem_bench(app);
  cfddem::bench::add_voidfraction_bench(app);
  cfddem::bench::add_gas_bench(app);
  cfddem::bench::add_coupled_bench(app);
  app.require_subcommand(1, 1);
  return cfddem::core::run_program("cfddem-bench", app, argc, argv, [] {});
}
