#pragma once
// Effective sizes of the seed's Eq. 14 and the note under its Table 4. Axes: x width,
// y depth (the thin axis of a pseudo-2-D bed), z vertical.
#include <string_view>

#include "solver/core/size_measure.hpp"
#include "solver/core/units.hpp"

namespace cfddem::refmap {

// The measures and the rule between them are core's (solver/core/size_measure.hpp), so that the
// solver's summary.json, the reports and the advice rate a mesh alike.
using Dims = core::SizeDims;
using core::effective_size;
using core::to_string;

// A point of the reference map (Fig. 11): x = S_c/d_p (Eq. 17), y = S_d/S_c (Eq. 16).
struct MapPoint {
  double cell_to_particle;
  double domain_to_cell;
  double alpha() const { return cell_to_particle * domain_to_cell; }  // Eq. 18: alpha = x y
};

// Aspect ratio of a cell, largest edge over smallest; the depth edge is ignored in 2-D.
double aspect_ratio(const core::Length3& cell, Dims dims);

}  // namespace cfddem::refmap
