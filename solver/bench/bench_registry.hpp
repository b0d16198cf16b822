#pragma once
// The subcommands of `cfddem-bench`: a *_bench.cpp file defines
//   static const cfddem::bench::Registration registered{"dem", "what it measures", setup};
#include "solver/core/subcommand_registry.hpp"

namespace cfddem::bench {

struct BenchProgram;
using Registry = core::SubcommandRegistry<BenchProgram>;
using Registration = Registry::Registration;

}  // namespace cfddem::bench
