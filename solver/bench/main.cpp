// cfddem-bench: measured figures of the solver's hot paths (README "Benchmarks").
#include <CLI/CLI.hpp>

#include "solver/bench/bench_registry.hpp"
#include "solver/core/program.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem-bench: speed figures of the cfddem solver (medians of repeated runs; --json for records)"};
  cfddem::bench::Registry::attach(app);
  app.require_subcommand(1, 1);
  return cfddem::core::run_program("cfddem-bench", app, argc, argv, [] {});
}
