#pragma once
// Subcommands that register themselves from their own files, so a program gains a command
// without anyone editing its main():
//   static const Registry::Registration registered{"run", "what it does", setup};
// where setup(CLI::App& sub) adds the subcommand's options and callback. Each program has
// its own registry, SubcommandRegistry<ItsTag>.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace cfddem::core {

template <class Program>
class SubcommandRegistry {
 public:
  using Setup = std::function<void(CLI::App& subcommand)>;

  struct Entry {
    std::string name;
    std::string description;
    Setup setup;
  };

  struct Registration {
    Registration(std::string name, std::string description, Setup setup) {
      entries().push_back({std::move(name), std::move(description), std::move(setup)});
    }
  };

  static std::vector<Entry>& entries() {
    static std::vector<Entry> registered;
    return registered;
  }

  // Adds every registered subcommand to `app` (the caller then requires one).
  template <class App>
  static void attach(App& app) {
    for (auto& e : entries()) e.setup(*app.add_subcommand(e.name, e.description));
  }
};

}  // namespace cfddem::core
