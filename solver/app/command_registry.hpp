#pragma once
// The subcommands of `cfddem`: a *_command.cpp file defines
//   static const cfddem::app::Registration registered{"settle", "what it does", setup};
// The callback may throw core::InputError (exit 2) or any std::exception (exit 1).
#include "solver/core/subcommand_registry.hpp"

namespace cfddem::app {

struct CfddemProgram;
using Registry = core::SubcommandRegistry<CfddemProgram>;
using Registration = Registry::Registration;

}  // namespace cfddem::app
