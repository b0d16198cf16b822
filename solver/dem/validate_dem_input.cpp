#include "solver/dem/validate_dem_input.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/dem/contact_material.hpp"
#include "solver/neighbor/cell_list.hpp"

namespace cfddem::dem {

namespace {
using core::InputError;

std::string str(Real v) { return fmt::format("{:.6g}", v); }

void require_positive(Real v, const char* field) {
  if (!(std::isfinite(v) && v > 0.0)) throw InputError(field, str(v), "must be a positive finite number");
}
void require_non_negative(Real v, const std::string& field) {
  if (!(std::isfinite(v) && v >= 0.0)) throw InputError(field, str(v), "must be a finite number >= 0");
}
void require_restitution(Real e, const char* field) {
  if (!(e > 0.0 && e <= 1.0)) throw InputError(field, str(e), "must be in (0, 1]");
}

void check_settings(const DemSettings& s) {
  require_positive(s.time_step, "time_step");
  require_positive(s.normal_stiffness, "normal_stiffness");
  require_restitution(s.restitution, "restitution");
  require_restitution(s.wall_restitution, "wall_restitution");
  require_non_negative(s.friction, "friction");
  for (int f = 0; f < BoxWalls::kFaces; ++f) require_non_negative(s.walls.friction[f], fmt::format("walls.friction[{}]", f));
  require_non_negative(s.rolling_friction, "rolling_friction");
  require_positive(s.tangential_stiffness_ratio, "tangential_stiffness_ratio");
  require_positive(s.skin, "skin");
  require_positive(s.near_skin, "near_skin");
  require_positive(s.max_step_fraction, "max_step_fraction");
  require_non_negative(s.overlap_tolerance, "overlap_tolerance");
  for (int a = 0; a < 3; ++a)
    if (!(s.walls.hi[a] > s.walls.lo[a])) throw InputError("walls", fmt::format("axis {}", a), "upper face must lie above the lower one");
}

void check_particle(const Particles& p, std::size_t i, const DemSettings& s) {
  const std::string where = fmt::format("particles[{}]", p.id[i]);
  if (!(std::isfinite(p.radius[i]) && p.radius[i] > 0.0)) throw InputError(where + ".radius", str(p.radius[i]), "must be positive");
  if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0.0)) throw InputError(where + ".density", str(p.density(i)), "must be positive");
  for (int face = 0; face < BoxWalls::kFaces; ++face) {
    const Real gap = s.walls.gap(face, p.position[i]);
    if (!(gap > 0.0))
      throw InputError(where + ".position", fmt::format("({:.6g}, {:.6g}, {:.6g})", p.position[i][0], p.position[i][1], p.position[i][2]),
                       "must lie inside the box");
    if (p.radius[i] - gap > s.overlap_tolerance * p.radius[i])
      throw InputError(where + ".position", fmt::format("wall overlap {:.3g} m", p.radius[i] - gap),
                       fmt::format("overlap with wall {} must not exceed {} of the radius", face, s.overlap_tolerance));
  }
}

void check_pair_overlaps(const Particles& p, const DemSettings& s) {
  Real r_max = 0.0;
  for (const Real r : p.radius) r_max = std::max(r_max, r);
  // A particle touches at most one face per axis (the engine keeps one wall contact per axis).
  for (int a = 0; a < 3; ++a)
    if (!(s.walls.hi[a] - s.walls.lo[a] > 2.0 * r_max))
      throw InputError("walls", fmt::format("axis {} width {:.4g} m", a, s.walls.hi[a] - s.walls.lo[a]),
                       fmt::format("the box must be wider than the largest particle diameter {:.4g} m", 2.0 * r_max));
  // Cells of edge 2 r_max: every touching pair lies in neighbouring cells. Pairs are tested as they
  // are met and the first overlap ends the check, so a bed of piled-up particles is refused at once
  // and a valid bed costs O(N) (a cell holds a bounded number of spheres that do not overlap).
  neighbor::CellList cells({s.walls.lo, s.walls.hi}, 2.0 * r_max);
  cells.bin(p.position);
  const auto& n = cells.counts();
  const auto& start = cells.cell_start();
  const auto& members = cells.cell_members();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int c = cells.particle_cell()[i];
    const int ix = c % n[0], iy = (c / n[0]) % n[1], iz = c / (n[0] * n[1]);
    for (int z = std::max(0, iz - 1); z <= std::min(n[2] - 1, iz + 1); ++z)
      for (int y = std::max(0, iy - 1); y <= std::min(n[1] - 1, iy + 1); ++y)
        for (int x = std::max(0, ix - 1); x <= std::min(n[0] - 1, ix + 1); ++x) {
          const int cell = x + n[0] * (y + n[1] * z);
          for (int k = start[cell]; k < start[cell + 1]; ++k) {
            const auto j = static_cast<std::size_t>(members[k]);
            if (j <= i) continue;
            const Real overlap = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
            if (overlap > s.overlap_tolerance * std::min(p.radius[i], p.radius[j]))
              throw InputError(fmt::format("particles[{}]", p.id[i]), fmt::format("overlap {:.3g} m with particle {}", overlap, p.id[j]),
                               fmt::format("initial overlaps must not exceed {} of the smaller radius", s.overlap_tolerance));
          }
        }
  }
}

// Collision time grows with the effective mass, so the lightest particle sets the shortest one:
// two of them (m/2) for pairs, one against a wall (m).
Real shortest_collision_time(const Particles& p, const DemSettings& s) {
  const Real m_min = *std::min_element(p.mass.begin(), p.mass.end());
  const Real t_pp = p.size() > 1 ? collision_time(s.normal_stiffness, 0.5 * m_min, damping_ratio(s.restitution)) : 1e300;
  const Real t_pw = collision_time(s.normal_stiffness, m_min, damping_ratio(s.wall_restitution));
  return std::min(t_pp, t_pw);
}
}  // namespace

Real validate_dem_input(const Particles& particles, const DemSettings& settings) {
  check_settings(settings);
  if (particles.size() == 0) throw InputError("particles", "0", "a DEM scene needs at least one particle");
  for (std::size_t i = 0; i < particles.size(); ++i) check_particle(particles, i, settings);
  check_pair_overlaps(particles, settings);
  const Real t_c = shortest_collision_time(particles, settings);
  const Real largest = settings.max_step_fraction * t_c;
  if (settings.time_step > largest)
    throw InputError("time_step", str(settings.time_step),
                     fmt::format("must be at most {} of the shortest collision time {:.3g} s (ratio dt/t_c = {:.3g}); "
                                 "the largest allowed step is {:.3g} s",
                                 settings.max_step_fraction, t_c, settings.time_step / t_c, largest));
  return t_c;
}

}  // namespace cfddem::dem
