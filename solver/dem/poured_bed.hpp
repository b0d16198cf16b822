#pragma once
// A loose initial bed to pour: spheres on a jittered cubic lattice filling the lower part of the box,
// with small random velocities, none touching each other or a wall (the role of LIGGGHTS'
// insert/pack in reports/generated/dem/liggghts/in.settle, with the same fill height of 200 mm).
#include <cstdint>
#include <vector>

#include "solver/dem/box_walls.hpp"
#include "solver/dem/particles.hpp"

namespace cfddem::dem {

struct PourSpec {
  int count = 17560;                // reference bed: 0.039 kg of 1.545 mm polystyrene
  Real radius = 0.5 * 1.545e-3;
  Real density = 1150.0;
  Vec3 box_lo = Vec3::Zero();
  Vec3 box_hi{0.09, 0.008, 0.5};
  Real fill_height = 0.2;           // lattice sites up to this height above the floor
  Real spacing = 2.0e-3;            // lattice constant
  Real jitter = 0.2e-3;             // uniform +- per axis; spacing - 2 jitter must exceed the diameter
  Real speed = 0.05;                // uniform +- per velocity component
  std::uint64_t seed = 1;
  // Per particle, in pour order (a size distribution); empty: every particle has `radius`, which
  // must then be the largest of these (the lattice is spaced for it).
  std::vector<Real> radii;
};

// core::InputError naming the PourSpec field ("count", "spacing") when the spec is inconsistent or
// the particles do not fit; callers put their own name for the field in front.
Particles poured_bed(const PourSpec& spec);

// The lattice sites a pour holds below its fill height (what poured_bed chooses `count` of).
long pour_sites(const PourSpec& spec);

// A pour of `count` spheres of `radius` into the box lo-hi, scaled from the reference bed's pour
// (PourSpec's defaults, which it reproduces exactly): lattice spacing and jitter in proportion to the
// diameter, sites up to 0.4 of the box height, or higher as far as the box allows when the
// particles need it. Throws core::InputError("count", ...) with the most the box holds when they do
// not fit.
PourSpec fitted_pour(int count, Real radius, Real density, const Vec3& box_lo, const Vec3& box_hi, std::uint64_t seed);

}  // namespace cfddem::dem
