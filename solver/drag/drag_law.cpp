#include "solver/drag/drag_law.hpp"

#include <string>

#include "solver/core/input_error.hpp"

namespace cfddem::drag {

namespace {
template <std::size_t I = 0>
bool assign_by_name(std::string_view name, DragLaw& out) {
  if constexpr (I < std::variant_size_v<DragLaw>) {
    using Law = std::variant_alternative_t<I, DragLaw>;
    if (name == Law::name) {
      out = Law{};
      return true;
    }
    return assign_by_name<I + 1>(name, out);
  } else {
    return false;
  }
}
}  // namespace

DragLaw drag_law_from_name(std::string_view name, std::string_view field) {
  DragLaw law;
  if (!assign_by_name(name, law)) {
    std::string names;
    for (const auto n : kDragLawNames) names += (names.empty() ? "" : ", ") + std::string(n);
    throw core::InputError(std::string(field), name, "must be one of " + names);
  }
  return law;
}

std::string_view name_of(const DragLaw& law) {
  return std::visit([](const auto& l) -> std::string_view { return l.name; }, law);
}

}  // namespace cfddem::drag
