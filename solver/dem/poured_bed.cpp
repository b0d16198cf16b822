#include "solver/dem/poured_bed.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::dem {

Particles poured_bed(const PourSpec& s) {
  using core::InputError;
  if (s.count <= 0) throw InputError("count", fmt::format("{}", s.count), "must be positive");
  if (!(s.radius > 0.0 && s.density > 0.0)) throw InputError("radius/density", fmt::format("{}/{}", s.radius, s.density), "must be positive");
  if (!(s.spacing - 2.0 * s.jitter > 2.0 * s.radius))
    throw InputError("spacing", fmt::format("{}", s.spacing), "minus twice the jitter must exceed the diameter");
  const Real margin = s.radius + s.jitter + 1e-3 * s.radius;
  int sites[3];
  Vec3 top = s.box_hi;
  top[2] = std::min(s.box_hi[2], s.box_lo[2] + s.fill_height);
  for (int a = 0; a < 3; ++a) {
    const Real room = top[a] - s.box_lo[a] - 2.0 * margin;
    sites[a] = room < 0.0 ? 0 : static_cast<int>(std::floor(room / s.spacing)) + 1;
  }
  const long total = static_cast<long>(sites[0]) * sites[1] * sites[2];
  if (total < s.count)
    throw InputError("count", fmt::format("{}", s.count),
                     fmt::format("must fit the {} lattice sites below {} m (spacing {} m)", total, s.fill_height, s.spacing));
  std::mt19937_64 rng(s.seed);
  std::vector<long> chosen(static_cast<std::size_t>(total));
  std::iota(chosen.begin(), chosen.end(), 0L);
  std::shuffle(chosen.begin(), chosen.end(), rng);
  chosen.resize(static_cast<std::size_t>(s.count));
  std::sort(chosen.begin(), chosen.end());
  std::uniform_real_distribution<Real> unit(-1.0, 1.0);
  Particles p;
  for (const long site : chosen) {
    const long ix = site % sites[0], iy = (site / sites[0]) % sites[1], iz = site / (static_cast<long>(sites[0]) * sites[1]);
    Vec3 x(static_cast<Real>(ix), static_cast<Real>(iy), static_cast<Real>(iz));
    x = s.box_lo + Vec3::Constant(margin) + s.spacing * x;
    for (int a = 0; a < 3; ++a) x[a] += s.jitter * unit(rng);
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = s.speed * unit(rng);
    p.add(x, v, s.radius, s.density);
  }
  return p;
}

}  // namespace cfddem::dem
