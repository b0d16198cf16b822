#include "solver/core/units.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

namespace {

struct Unit {
  std::string_view suffix;
  double metres;
};
constexpr std::array<Unit, 5> kUnits{{{"mm", 1e-3}, {"cm", 1e-2}, {"um", 1e-6}, {"\xc2\xb5m", 1e-6}, {"m", 1.0}}};

std::vector<std::string_view> split_on_x(std::string_view text) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == 'x' || text[i] == 'X') {
      parts.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  return parts;
}

// Splits "1.5mm" into number "1.5" and unit "mm"; the unit is empty when absent.
std::pair<std::string_view, std::string_view> split_unit(std::string_view text) {
  std::size_t end = text.size();
  while (end > 0) {
    const char c = text[end - 1];
    const bool numeric = (c >= '0' && c <= '9') || c == '.';
    if (numeric) break;
    --end;
  }
  return {text.substr(0, end), text.substr(end)};
}

std::optional<double> unit_factor(std::string_view unit) {
  for (const auto& u : kUnits) {
    if (u.suffix == unit) return u.metres;
  }
  return std::nullopt;
}

double parse_number(std::string_view number, std::string_view whole, std::string_view field) {
  double value = 0.0;
  const char* first = number.data();
  const char* last = number.data() + number.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec == std::errc::result_out_of_range && ptr == last) {
    throw InputError(std::string(field), whole, "is out of the range of a double");
  }
  if (number.empty() || ec != std::errc() || ptr != last) {
    throw InputError(std::string(field), whole, "is not a number with an optional unit (m, cm, mm, um)");
  }
  if (!std::isfinite(value)) throw InputError(std::string(field), whole, "must be finite");
  return value;
}

double length_with_unit(std::string_view text, std::string_view default_unit, std::string_view whole,
                        std::string_view field) {
  auto [number, unit] = split_unit(text);
  if (number.empty()) throw InputError(std::string(field), whole, "is not a number with an optional unit (m, cm, mm, um)");
  if (unit.empty()) unit = default_unit;
  const auto factor = unit_factor(unit.empty() ? "m" : unit);
  if (!factor) {
    throw InputError(std::string(field), whole,
                     "has unknown unit '" + printable(unit) + "' (use m, cm, mm or um)");
  }
  const double value = parse_number(number, whole, field) * *factor;
  if (!(value > 0.0)) throw InputError(std::string(field), whole, "must be a positive length");
  if (!std::isfinite(value)) throw InputError(std::string(field), whole, "must be finite");
  return value;
}

}  // namespace

double parse_length(std::string_view text, std::string_view field) {
  return length_with_unit(text, "", text, field);
}

Length3 parse_length_triple(std::string_view text, std::string_view field) {
  const auto parts = split_on_x(text);
  if (parts.size() != 3) {
    throw InputError(std::string(field), text, "must be three lengths LXxLYxLZ, e.g. 90x8x500mm");
  }
  const std::string_view shared_unit = split_unit(parts[2]).second;
  if (shared_unit.empty()) {
    for (const auto& p : parts) {
      if (!split_unit(p).second.empty()) {
        throw InputError(std::string(field), text, "has a unit on some lengths only: write it on the last one or on all");
      }
    }
  }
  Length3 out{};
  for (std::size_t i = 0; i < 3; ++i) out[i] = length_with_unit(parts[i], shared_unit, text, field);
  return out;
}

Count3 parse_count_triple(std::string_view text, std::string_view field) {
  const auto parts = split_on_x(text);
  if (parts.size() != 3) {
    throw InputError(std::string(field), text, "must be three cell counts NXxNYxNZ, e.g. 36x3x200");
  }
  Count3 out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string_view p = parts[i];
    long value = 0;
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), value);
    if (p.empty() || ec != std::errc() || ptr != p.data() + p.size()) {
      throw InputError(std::string(field), text, "must be three whole cell counts NXxNYxNZ");
    }
    if (value < 1 || value > kMaxCellsPerAxis) {
      throw InputError(std::string(field), text, "needs between 1 and 1000000 cells per axis");
    }
    out[i] = static_cast<int>(value);
  }
  return out;
}

}  // namespace cfddem::core
