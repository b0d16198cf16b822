#include "solver/void_fraction/kernel_smoothing.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

namespace {

// F(t) for t in [-1, 1]: the triweight's integral from 0 to t.
core::Real triweight_antiderivative(core::Real t) {
  t = std::clamp(t, core::Real(-1), core::Real(1));
  const core::Real t2 = t * t;
  return core::Real(35) / 32 * t * (1 + t2 * (-1 + t2 * (core::Real(3) / 5 - t2 / 7)));
}

// The shares of cells [first, first + count) of one axis: the kernel centred at c (in cells, from
// the box's low face) with half-width w (in cells), mirrored at both walls, renormalised.
int axis_shares(core::Real c, core::Real w, int cells, core::Real* share, int& first) {
  first = std::max(0, static_cast<int>(std::floor(c - w)));
  const int last = std::min(cells - 1, static_cast<int>(std::floor(c + w)));
  const core::Real low_image = -c, high_image = 2 * cells - c;  // mirror images of the centre
  core::Real total = 0;
  for (int i = first; i <= last; ++i) {
    const core::Real a = i, b = i + 1;
    core::Real s = triweight_integral((a - c) / w, (b - c) / w);
    if (c - w < 0) s += triweight_integral((a - low_image) / w, (b - low_image) / w);
    if (c + w > cells) s += triweight_integral((a - high_image) / w, (b - high_image) / w);
    share[i - first] = s;
    total += s;
  }
  const int count = last - first + 1;
  for (int i = 0; i < count; ++i) share[i] /= total;
  return count;
}

}  // namespace

core::Real triweight_integral(core::Real a, core::Real b) {
  return triweight_antiderivative(b) - triweight_antiderivative(a);
}

KernelSmoothing::KernelSmoothing(core::Real support_over_diameter) : support_over_diameter_(support_over_diameter) {
  if (!std::isfinite(support_over_diameter) || !(support_over_diameter > 0)) {
    throw core::InputError("kernel.support_over_diameter", fmt::format("{}", support_over_diameter),
                           "must be finite and positive");
  }
}

void KernelSmoothing::map(const CellLocator& at, const core::Vec3& centre, core::Real radius,
                          WeightBuffer& out) const {
  const grid::StructuredGrid& g = at.grid();
  const core::Real h = support_over_diameter_ * 2 * radius;
  // Shares per axis; the support spans at most 2 h / spacing + 2 cells, kept in the scratch buffer.
  int first[3], count[3];
  std::size_t offset[3];
  std::size_t needed = 0;
  for (int a = 0; a < 3; ++a) {
    offset[a] = needed;
    needed += static_cast<std::size_t>(std::min<core::Real>(g.cells(a), 2 * h * at.inverse_spacing(a) + 3));
  }
  if (out.scratch.size() < needed) out.scratch.resize(needed);
  for (int a = 0; a < 3; ++a) {
    const core::Real c = std::clamp(at.scaled(a, centre[a]), core::Real(0), core::Real(g.cells(a)));
    count[a] = axis_shares(c, h * at.inverse_spacing(a), g.cells(a), out.scratch.data() + offset[a], first[a]);
  }
  const core::Real volume = sphere_volume(radius);
  const std::size_t start = out.cells.size();
  const core::Real* sx = out.scratch.data() + offset[0];
  const core::Real* sy = out.scratch.data() + offset[1];
  const core::Real* sz = out.scratch.data() + offset[2];
  for (int k = 0; k < count[2]; ++k)
    for (int j = 0; j < count[1]; ++j)
      for (int i = 0; i < count[0]; ++i) {
        const core::Real share = sx[i] * sy[j] * sz[k];
        if (share > 0) out.add(g.linear(first[0] + i, first[1] + j, first[2] + k), volume * share);
      }
  out.finish_particle(start, 0);
}

}  // namespace cfddem::void_fraction
