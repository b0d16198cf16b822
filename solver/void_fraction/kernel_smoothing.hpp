#pragma once
// Kernel smoothing: the particle volume V_p is spread by a smoothing kernel of physical bandwidth
// h = support_over_diameter * d_p, and each cell receives V_p times the kernel's integral over it.
// The kernel is the separable product of the 1-D triweight k(s) = 35/(32 h) (1 - s^2/h^2)^3 on
// |s| < h (compact, twice differentiable at its edge, unit integral), so a cell's share is the
// product of three 1-D integrals, each a difference of the closed-form antiderivative
// F(t) = 35/32 (t - t^3 + 3 t^5/5 - t^7/7), t = s/h: exact, with no quadrature error. At a wall
// the part of the kernel beyond it is mirrored back inside (a reflecting boundary, as diffusion-
// based averaging treats walls: Sun & Xiao, Int. J. Multiphase Flow 72 (2015) 233), and each axis's
// shares are renormalised to one, so the particle's whole volume stays in the domain to round-off.
// Unlike sampling the kernel at cell centres, this stays a smoothing on cells larger than h: a
// particle near a face shares its volume with the cell beyond (a centre sample would give PCM).
#include "solver/void_fraction/cell_locator.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

// The triweight's integral over [a, b] (in units of h, relative to the centre), 0 to 1.
core::Real triweight_integral(core::Real a, core::Real b);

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
