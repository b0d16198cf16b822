#pragma once
// Monitors of cell-centred gas fields. Probes read state and never write it.
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::probes {

using core::Real;
using core::Vec3;

// Cross-section average of a cell field at height z (the seed's pressure monitors at 5 and
// 45 mm above the distributor): the mean over the x-y layer, linear between the two
// cell-centre layers around z, and the nearest layer's value below the first or above the
// last centre.
Real cross_section_average(const grid::StructuredGrid& grid, const std::vector<Real>& field, Real z);

// The value of the cell holding `point`, as a point probe sees it (local voidage at 45 mm).
Real cell_value_at(const grid::StructuredGrid& grid, const std::vector<Real>& field, const Vec3& point);

struct Extremes {
  Real minimum;
  Real maximum;
};
Extremes extremes(const std::vector<Real>& field);

}  // namespace cfddem::probes
