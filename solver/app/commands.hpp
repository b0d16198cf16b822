#pragma once
// The subcommands of `cfddem`, one per *_command.cpp file; main() adds them in the order --help
// lists them. Each callback may throw core::InputError (exit 2) or any std::exception (exit 1).
namespace CLI {
class App;
}

namespace cfddem::app {

void add_settle_command(CLI::App& app);  // settle_command.cpp
void add_run_command(CLI::App& app);     // run_command.cpp
void add_extend_command(CLI::App& app);  // extend_command.cpp
void add_check_command(CLI::App& app);   // check_command.cpp

}  // namespace cfddem::app
