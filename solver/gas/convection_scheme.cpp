#include "solver/gas/convection_scheme.hpp"

#include "solver/core/named_choices.hpp"

namespace cfddem::gas {

std::vector<std::string> convection_scheme_names() { return core::alternative_names<ConvectionScheme>(); }

ConvectionScheme convection_scheme_named(const char* name) {
  return core::alternative_named<ConvectionScheme>(name, "gas.convection");
}

}  // namespace cfddem::gas
