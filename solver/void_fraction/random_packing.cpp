#include "solver/void_fraction/random_packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"

namespace cfddem::void_fraction {

namespace {

using core::Real;
using core::Vec3;

struct CellList {
  Vec3 lo;
  Real size;
  int n[3];
  std::vector<std::size_t> start, order;

  int cell_of(Real x, int a) const { return std::clamp(static_cast<int>((x - lo[a]) / size), 0, n[a] - 1); }
  std::size_t index(int i, int j, int k) const { return i + static_cast<std::size_t>(n[0]) * (j + n[1] * k); }

  void build(const std::vector<Vec3>& p) {
    const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    start.assign(cells + 1, 0);
    for (const auto& c : p) ++start[index(cell_of(c[0], 0), cell_of(c[1], 1), cell_of(c[2], 2)) + 1];
    for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    order.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      order[fill[index(cell_of(p[i][0], 0), cell_of(p[i][1], 1), cell_of(p[i][2], 2))]++] = i;
  }
};

// One Gauss-Seidel sweep: every overlapping pair is pushed apart symmetrically by its full
// overlap; returns the largest overlap met.
Real relax_sweep(std::vector<Vec3>& p, const CellList& list, Real d, const Vec3& lo, const Vec3& hi) {
  Real worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int ci[3] = {list.cell_of(p[i][0], 0), list.cell_of(p[i][1], 1), list.cell_of(p[i][2], 2)};
    for (int k = std::max(ci[2] - 1, 0); k <= std::min(ci[2] + 1, list.n[2] - 1); ++k)
      for (int j = std::max(ci[1] - 1, 0); j <= std::min(ci[1] + 1, list.n[1] - 1); ++j)
        for (int l = std::max(ci[0] - 1, 0); l <= std::min(ci[0] + 1, list.n[0] - 1); ++l) {
          const std::size_t c = list.index(l, j, k);
          for (std::size_t s = list.start[c]; s < list.start[c + 1]; ++s) {
            const std::size_t q = list.order[s];
            if (q <= i) continue;
            const Vec3 sep = p[q] - p[i];
            const Real dist2 = sep.squaredNorm();
            if (dist2 >= d * d) continue;
            const Real dist = std::sqrt(dist2);
            const Real overlap = d - dist;
            worst = std::max(worst, overlap);
            const Vec3 dir = dist > 0 ? Vec3(sep / dist) : Vec3(0, 0, 1);
            p[i] -= 0.5 * 1.05 * overlap * dir;  // slight over-relaxation speeds convergence
            p[q] += 0.5 * 1.05 * overlap * dir;
            p[i] = p[i].cwiseMax(lo).cwiseMin(hi);
            p[q] = p[q].cwiseMax(lo).cwiseMin(hi);
          }
        }
  }
  return worst;
}

}  // namespace

Packing random_packing(const PackingSpec& spec) {
  const Real r = spec.radius;
  if (!std::isfinite(r) || !(r > 0) || !((spec.region.extent().array() > 2 * r).all())) {
    throw core::InputError("packing.radius", fmt::format("{}", r), "must be positive and fit the region");
  }
  Packing out;
  out.solid_fraction = static_cast<Real>(spec.count) * sphere_volume(r) / spec.region.volume();
  if (out.solid_fraction > 0.64) {
    throw core::InputError("packing.count", std::to_string(spec.count),
                           fmt::format("gives solid fraction {:.3f}, above random close packing 0.64", out.solid_fraction));
  }
  const Vec3 lo = spec.region.lo.array() + r, hi = spec.region.hi.array() - r;
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<Real> unit(0, 1);
  out.centres.resize(spec.count);
  for (auto& c : out.centres)
    for (int a = 0; a < 3; ++a) c[a] = lo[a] + unit(rng) * (hi[a] - lo[a]);
  CellList list;
  list.lo = spec.region.lo;
  list.size = 2 * r;
  for (int a = 0; a < 3; ++a) list.n[a] = std::max(1, static_cast<int>(spec.region.extent()[a] / list.size));
  list.size = std::max({spec.region.extent()[0] / list.n[0], spec.region.extent()[1] / list.n[1],
                        spec.region.extent()[2] / list.n[2]});
  for (out.sweeps = 0; out.sweeps < spec.max_sweeps; ++out.sweeps) {
    list.build(out.centres);  // fresh every sweep, so the final overlap check misses no pair
    out.max_overlap = relax_sweep(out.centres, list, 2 * r, lo, hi) / (2 * r);
    if (out.max_overlap <= spec.overlap_tolerance) {
      out.converged = true;
      break;
    }
  }
  return out;
}

}  // namespace cfddem::void_fraction
