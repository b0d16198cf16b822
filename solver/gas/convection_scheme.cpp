#include "solver/gas/convection_scheme.hpp"

#include <string>

#include "solver/core/input_error.hpp"

namespace cfddem::gas {

ConvectionScheme convection_scheme_named(const char* name) {
  const std::string n = name;
  if (n == FirstOrderUpwind::name) return FirstOrderUpwind{};
  if (n == Quick::name) return Quick{};
  if (n == VanLeerTvd::name) return VanLeerTvd{};
  throw core::InputError("gas.convection", n, "must be one of upwind, quick, van_leer");
}

}  // namespace cfddem::gas
