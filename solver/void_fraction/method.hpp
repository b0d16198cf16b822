#pragma once
// The void-fraction methods a scene can choose; ParticleMapper dispatches on the variant
// once per call and runs a loop typed on the chosen method (solver/README.md section 9).
#include <string>
#include <variant>
#include <vector>

#include "solver/void_fraction/exact_overlap.hpp"
#include "solver/void_fraction/kernel_smoothing.hpp"
#include "solver/void_fraction/pcm.hpp"
#include "solver/void_fraction/satellite.hpp"

namespace cfddem::void_fraction {

using Method = std::variant<Pcm, ExactOverlap, Satellite, KernelSmoothing>;

inline std::string method_name(const Method& m) {
  return std::visit([](const auto& typed) { return std::string(typed.name); }, m);
}

// The methods' names ("pcm", "exact", "satellite", "kernel"), from the variant; the method of a
// name, or core::InputError naming `field`.
std::vector<std::string> method_names();
Method method_from_name(const std::string& name, const std::string& field = "void_fraction.method");

}  // namespace cfddem::void_fraction
