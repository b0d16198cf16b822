// cfddem: the CFD-DEM solver's program; its subcommands register themselves (command_registry.hpp).
#include <CLI/CLI.hpp>

#include <iostream>

#include "solver/app/command_registry.hpp"
#include "solver/core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"cfddem: CFD-DEM solver of the cfddem toolkit"};
  for (auto& command : cfddem::app::commands()) command.setup(*app.add_subcommand(command.name, command.description));
  app.require_subcommand(1, 1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cfddem: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const cfddem::core::InputError& e) {
    std::cerr << "cfddem: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cfddem: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
