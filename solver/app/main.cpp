// cfddem: the CFD-DEM solver's program; its subcommands are defined one per file (commands.hpp).
#include <CLI/CLI.hpp>

#include "solver/app/commands.hpp"
#include "solver/core/program.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem: CFD-DEM solver of the cfddem toolkit"};
  cfddem::app::add_settle_command(app);
  cfddem::app::add_run_command(app);
  cfddem::app::add_extend_command(app);
  cfddem::app::add_check_command(app);
  app.require_subcommand(1, 1);
  return cfddem::core::run_program("cfddem", app, argc, argv, [] {});
}
