#pragma once
// The cell void fraction eps = 1 - (solid volume in the cell) / dV_c from a particle-to-
// cell map, with an optional lower clamp (the seed's PCM runs used eps >= 0.35). The
// solid volume a clamp removes is counted and returned, never silently dropped.
#include <cstddef>
#include <limits>
#include <vector>

#include "solver/grid/structured_grid.hpp"
#include "solver/void_fraction/cell_weights.hpp"

namespace cfddem::void_fraction {

struct EpsClamp {
  core::Real minimum = -std::numeric_limits<core::Real>::infinity();  // off by default
  bool active() const noexcept { return minimum > -std::numeric_limits<core::Real>::infinity(); }
  // Throws core::InputError naming "void_fraction.clamp" unless 0 <= minimum < 1.
  static EpsClamp at(core::Real minimum);
};

struct VoidFractionField {
  std::vector<core::Real> eps;            // per cell, after the clamp
  std::vector<core::Real> solid_volume;   // per cell, before the clamp [m^3]
  core::Real min_eps_unclamped = 1;       // lowest eps before the clamp
  core::Real removed_by_clamp = 0;        // solid volume the clamp removed [m^3]
  std::size_t clamped_cells = 0;
  core::Real outside_volume = 0;          // particle volume beyond the walls [m^3]
};

void assemble_void_fraction(const grid::StructuredGrid& grid, const CellWeights& weights, const EpsClamp& clamp,
                            VoidFractionField& out);

}  // namespace cfddem::void_fraction
