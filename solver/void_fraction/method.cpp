#include "solver/void_fraction/method.hpp"

#include "solver/core/named_choices.hpp"

namespace cfddem::void_fraction {

std::vector<std::string> method_names() { return core::alternative_names<Method>(); }

Method method_from_name(const std::string& name, const std::string& field) {
  return core::alternative_named<Method>(name, field);
}

}  // namespace cfddem::void_fraction
