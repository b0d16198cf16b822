#pragma once
// The one way every cfddem program turns exceptions into exit codes (README "Conventions"):
// 0 success, 1 run failure, 2 bad input or usage, each error one line on stderr.
#include <functional>
#include <string_view>

namespace CLI {
class App;
}

namespace cfddem::core {

// Parses the command line into `app`, then runs `body`.
int run_program(std::string_view name, CLI::App& app, int argc, char** argv, const std::function<void()>& body);

}  // namespace cfddem::core
