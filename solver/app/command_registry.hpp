#pragma once
// Self-registration of cfddem subcommands: a *_command.cpp file defines
//   static const cfddem::app::Registration registered{"settle", "what it does", setup};
// where setup(CLI::App& sub) adds the subcommand's options and its callback. The callback may throw
// core::InputError (exit 2) or any std::exception (exit 1).
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cfddem::app {

using Setup = std::function<void(CLI::App& subcommand)>;

struct Command {
  std::string name;
  std::string description;
  Setup setup;
};

std::vector<Command>& commands();

struct Registration {
  Registration(std::string name, std::string description, Setup setup);
};

}  // namespace cfddem::app
