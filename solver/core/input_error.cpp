#include "solver/core/input_error.hpp"

#include <fmt/format.h>

namespace cfddem::core {

namespace {

std::string message(const std::string& field, std::string_view value, const std::string& rule) {
  // The field may hold a user's key: escaped like the value, so a NUL or escape code cannot cut or
  // garble the line.
  return fmt::format("{}: '{}' {}", printable(field, 200), printable(value), rule);
}
}  // namespace

InputError::InputError(std::string field, std::string_view value, std::string rule)
    : std::runtime_error(message(field, value, rule)),
      field_(std::move(field)),
      value_(printable(value)),
      rule_(std::move(rule)) {}

std::string printable(std::string_view value, std::size_t max_shown) {
  std::string out;
  for (const char c : value.substr(0, max_shown)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      out += fmt::format("\\x{:02x}", byte);
    }
  }
  if (value.size() > max_shown) out += "...";
  return out;
}

}  // namespace cfddem::core
