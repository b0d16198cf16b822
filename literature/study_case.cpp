#include "literature/study_case.hpp"

namespace cfddem::literature {

std::string_view to_string(Dimension d) {
  switch (d) {
    case Dimension::two_d: return "2D";
    case Dimension::pseudo_two_d: return "Pseudo2D";
    case Dimension::three_d: return "3D";
  }
  return "?";
}

std::string_view to_string(FluidSystem s) { return s == FluidSystem::gas_solid ? "G-S" : "L-S"; }

std::string_view to_string(VoidFractionMethod m) {
  switch (m) {
    case VoidFractionMethod::pcm: return "PCM";
    case VoidFractionMethod::analytical: return "Analytical";
    case VoidFractionMethod::not_specified: return "NS";
  }
  return "?";
}

}  // namespace cfddem::literature
