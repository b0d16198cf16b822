#include "solver/core/program.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

namespace {

// CLI11 reports an unknown command word as "A subcommand is required", without the word: named here.
void check_command_word(std::string_view name, const CLI::App& app, int argc, char** argv) {
  if (app.get_require_subcommand_min() == 0 || argc < 2 || argv[1][0] == '-') return;
  const std::string word = argv[1];
  std::string known;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (sub->check_name(word)) return;
    known += (known.empty() ? "" : ", ") + sub->get_name();
  }
  throw InputError("COMMAND", word, fmt::format("is not a command of {} (known: {})", name, known));
}

}  // namespace

int run_program(std::string_view name, CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  try {
    check_command_word(name, app, argc, argv);
    app.parse(argc, argv);
    body();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": " << e.what() << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace cfddem::core
