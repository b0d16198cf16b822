#pragma once
// Self-registration of cfddem-bench subcommands: a *_bench.cpp file defines
//   static const cfddem::bench::Registration registered{"dem", "what it measures", setup};
// where setup(CLI::App& sub) adds the subcommand's options and its callback.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cfddem::bench {

using Setup = std::function<void(CLI::App& subcommand)>;

struct Entry {
  std::string name;
  std::string description;
  Setup setup;
};

std::vector<Entry>& registry();

struct Registration {
  Registration(std::string name, std::string description, Setup setup);
};

}  // namespace cfddem::bench
