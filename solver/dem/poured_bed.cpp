#include "solver/dem/poured_bed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::dem {

namespace {

Real margin_of(const PourSpec& s) { return s.radius + s.jitter + 1e-3 * s.radius; }

// Lattice sites per axis below the fill height.
std::array<int, 3> lattice(const PourSpec& s) {
  const Real margin = margin_of(s);
  std::array<int, 3> sites{};
  Vec3 top = s.box_hi;
  top[2] = std::min(s.box_hi[2], s.box_lo[2] + s.fill_height);
  for (int a = 0; a < 3; ++a) {
    const Real room = top[a] - s.box_lo[a] - 2.0 * margin;
    sites[a] = room < 0.0 ? 0 : static_cast<int>(std::floor(room / s.spacing)) + 1;
  }
  return sites;
}

}  // namespace

long pour_sites(const PourSpec& s) {
  const auto sites = lattice(s);
  return static_cast<long>(sites[0]) * sites[1] * sites[2];
}

PourSpec fitted_pour(int count, Real radius, Real density, const Vec3& box_lo, const Vec3& box_hi, std::uint64_t seed) {
  PourSpec s;
  const Real scale = radius / s.radius;  // exactly 1 for the reference particles
  s.count = count;
  s.radius = radius;
  s.density = density;
  s.box_lo = box_lo;
  s.box_hi = box_hi;
  s.spacing *= scale;
  s.jitter *= scale;
  s.seed = seed;
  s.fill_height = 0.4 * (box_hi[2] - box_lo[2]);
  if (pour_sites(s) >= count) return s;
  // Layer by layer up to the top of the box.
  const auto per_layer = static_cast<long>(lattice(s)[0]) * lattice(s)[1];
  const Real full = box_hi[2] - box_lo[2];
  const long layers = per_layer > 0 ? (count + per_layer - 1) / per_layer : 0;
  s.fill_height = std::min(full, 2.0 * margin_of(s) + static_cast<Real>(layers - 1) * s.spacing + 1e-6 * s.spacing);
  if (per_layer == 0 || pour_sites(s) < count) {
    PourSpec whole = s;
    whole.fill_height = full;
    throw core::InputError("count", fmt::format("{}", count),
                           fmt::format("does not fit: the box holds at most {} spheres of {:.4g} mm poured on a loose "
                                       "lattice {:.4g} mm apart (use fewer, smaller ones or a larger box)",
                                       pour_sites(whole), 2e3 * radius, 1e3 * s.spacing));
  }
  return s;
}

Particles poured_bed(const PourSpec& s) {
  using core::InputError;
  if (s.count <= 0) throw InputError("count", fmt::format("{}", s.count), "must be positive");
  if (!(s.radius > 0.0 && s.density > 0.0)) throw InputError("radius/density", fmt::format("{}/{}", s.radius, s.density), "must be positive");
  if (!(s.spacing - 2.0 * s.jitter > 2.0 * s.radius))
    throw InputError("spacing", fmt::format("{}", s.spacing), "minus twice the jitter must exceed the diameter");
  if (!s.radii.empty()) {
    if (s.radii.size() != static_cast<std::size_t>(s.count))
      throw InputError("radii", fmt::format("{} radii", s.radii.size()), fmt::format("must be one per particle ({})", s.count));
    const auto [lo, hi] = std::minmax_element(s.radii.begin(), s.radii.end());
    if (!(*lo > 0.0 && *hi <= s.radius))
      throw InputError("radii", fmt::format("{}-{} m", *lo, *hi), fmt::format("must be positive and at most radius {} m", s.radius));
  }
  const Real margin = margin_of(s);
  const auto sites = lattice(s);
  const long total = pour_sites(s);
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
  std::size_t next = 0;
  for (const long site : chosen) {
    const long ix = site % sites[0], iy = (site / sites[0]) % sites[1], iz = site / (static_cast<long>(sites[0]) * sites[1]);
    Vec3 x(static_cast<Real>(ix), static_cast<Real>(iy), static_cast<Real>(iz));
    x = s.box_lo + Vec3::Constant(margin) + s.spacing * x;
    for (int a = 0; a < 3; ++a) x[a] += s.jitter * unit(rng);
    Vec3 v;
    for (int a = 0; a < 3; ++a) v[a] = s.speed * unit(rng);
    p.add(x, v, s.radii.empty() ? s.radius : s.radii[next++], s.density);
  }
  return p;
}

}  // namespace cfddem::dem
