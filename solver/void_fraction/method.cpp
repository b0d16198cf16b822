#include "solver/void_fraction/method.hpp"

#include "solver/core/input_error.hpp"

namespace cfddem::void_fraction {

Method method_from_name(const std::string& name, const std::string& field) {
  if (name == Pcm::name) return Pcm{};
  if (name == ExactOverlap::name) return ExactOverlap{};
  if (name == Satellite::name) return Satellite{};
  if (name == KernelSmoothing::name) return KernelSmoothing{};
  throw core::InputError(field, name, "must be one of pcm, exact, satellite, kernel");
}

}  // namespace cfddem::void_fraction
