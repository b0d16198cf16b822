#pragma once
// One catalogue per model family, so that the names a scene accepts, the names resolved_scene.json
// writes, the error messages and the --help lists all come from one place.
//
// A family of model types is a std::variant whose alternatives each carry
//   static constexpr const char* name = "...";
// (drag laws, void-fraction methods, interpolation and convection schemes): alternative_names,
// alternative_named and name_of_alternative derive everything from the variant, so that a new
// model is one new type and one entry in its variant. A family of settings that are not types is
// an enum with a table of (name, value) pairs: choice_names, choice_named and name_of_choice.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

namespace detail {

template <class Variant, std::size_t... I>
std::vector<std::string> names_of(std::index_sequence<I...>) {
  return {std::string(std::variant_alternative_t<I, Variant>::name)...};
}

template <class Variant, std::size_t... I>
bool emplace_named(std::string_view name, Variant& out, std::index_sequence<I...>) {
  return ((name == std::variant_alternative_t<I, Variant>::name ? (out.template emplace<I>(), true) : false) || ...);
}

}  // namespace detail

template <class Variant>
std::vector<std::string> alternative_names() {
  return detail::names_of<Variant>(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

// "a, b, c": for messages.
inline std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The alternative called `name`, default-constructed; core::InputError(field, name, "must be one of
// ...") otherwise.
template <class Variant>
Variant alternative_named(std::string_view name, std::string_view field) {
  Variant out;
  if (!detail::emplace_named(name, out, std::make_index_sequence<std::variant_size_v<Variant>>{})) throw InputError(std::string(field), name, "must be one of " + listed(alternative_names<Variant>()));
  return out;
}

template <class Variant>
std::string_view name_of_alternative(const Variant& v) {
  return std::visit([](const auto& alternative) -> std::string_view { return alternative.name; }, v);
}

template <class Enum, std::size_t N>
using ChoiceTable = std::array<std::pair<const char*, Enum>, N>;

template <class Enum, std::size_t N>
std::vector<std::string> choice_names(const ChoiceTable<Enum, N>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.first);
  return out;
}

template <class Enum, std::size_t N>
Enum choice_named(const ChoiceTable<Enum, N>& table, std::string_view name, std::string_view field) {
  for (const auto& [n, value] : table)
    if (name == n) return value;
  throw InputError(std::string(field), name, "must be one of " + listed(choice_names(table)));
}

template <class Enum, std::size_t N>
const char* name_of_choice(const ChoiceTable<Enum, N>& table, Enum value) {
  for (const auto& [n, v] : table)
    if (v == value) return n;
  return "?";
}

}  // namespace cfddem::core
