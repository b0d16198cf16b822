#pragma once
// Kernel smoothing: the particle volume is spread over the cells whose centres lie within
// the support radius h = support_over_diameter * d_p of the particle centre, with the
// weight w(s) = (1 - s^2/h^2)^3 of the distance s, normalised over those cells so the
// particle's whole volume stays in the domain (a wall-crossing particle is folded back
// inside, nothing is reported outside). When no cell centre is within h, the holding
// cell takes everything (the method then equals PCM), so coarse grids degrade to PCM.
#include "solver/void_fraction/cell_locator.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

struct KernelSmoothing {
  static constexpr const char* name = "kernel";

  // Throws core::InputError naming "kernel.support_over_diameter" unless finite and > 0.
  explicit KernelSmoothing(core::Real support_over_diameter = 1.5);

  core::Real support_over_diameter() const noexcept { return support_over_diameter_; }
  void map(const CellLocator& at, const core::Vec3& centre, core::Real radius, WeightBuffer& out) const;

 private:
  core::Real support_over_diameter_;
};

}  // namespace cfddem::void_fraction
