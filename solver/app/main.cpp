// cfddem: the CFD-DEM solver's program; its subcommands register themselves (command_registry.hpp).
#include <CLI/CLI.hpp>

#include "solver/app/command_registry.hpp"
#include "solver/core/program.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem: CFD-DEM solver of the cfddem toolkit"};
  cfddem::app::Registry::attach(app);
  app.require_subcommand(1, 1);
  return cfddem::core::run_program("cfddem", app, argc, argv, [] {});
}
