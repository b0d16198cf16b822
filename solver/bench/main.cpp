// cfddem-bench: measured figures of the solver's hot paths (README "Benchmarks").
#include <CLI/CLI.hpp>

#include <iostream>

#include "solver/bench/bench_registry.hpp"
#include "solver/core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem-bench: speed figures of the cfddem solver (medians of repeated runs; --json for records)"};
  for (auto& entry : cfddem::bench::registry()) {
    auto* sub = app.add_subcommand(entry.name, entry.description);
    entry.setup(*sub);
  }
  app.require_subcommand(1, 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cfddem-bench: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const cfddem::core::InputError& e) {
    std::cerr << "cfddem-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cfddem-bench: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
