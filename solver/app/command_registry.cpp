#include "solver/app/command_registry.hpp"

namespace cfddem::app {

std::vector<Command>& commands() {
  static std::vector<Command> registered;
  return registered;
}

Registration::Registration(std::string name, std::string description, Setup setup) {
  commands().push_back({std::move(name), std::move(description), std::move(setup)});
}

}  // namespace cfddem::app
