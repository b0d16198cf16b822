#pragma once
// Bad user input, reported as one line that names the field, the value and the rule
// broken. Every program maps it to exit code 2 (see README "Exit codes").
#include <stdexcept>
#include <string>
#include <string_view>

namespace cfddem::core {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string_view value, std::string rule);

  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& rule() const noexcept { return rule_; }

 private:
  std::string field_;
  std::string value_;
  std::string rule_;
};

// The value as it may be shown on one line: control and non-ASCII bytes escaped,
// long values shortened, so a message can never span lines or garble a terminal.
std::string printable(std::string_view value, std::size_t max_shown = 80);

}  // namespace cfddem::core
