#include "solver/drag/drag_law.hpp"

namespace cfddem::drag {

std::vector<std::string> drag_law_names() { return core::alternative_names<DragLaw>(); }

DragLaw drag_law_from_name(std::string_view name, std::string_view field) {
  return core::alternative_named<DragLaw>(name, field);
}

std::string_view name_of(const DragLaw& law) { return core::name_of_alternative(law); }

}  // namespace cfddem::drag
