#pragma once
// The effective sizes of seed Eq. 14 and the one rule that picks between them, shared by the
// solver's summary.json, the reports and cfddem-advise. Axes: x width, y depth (the thin axis of a
// pseudo-2-D bed), z vertical.
//
// One mesh: area-based sizes exactly when one cell spans the depth (the seed's reading of 2-D and
// pseudo-2-D literature cases under its Table 4), volume-based otherwise.
// One sweep: a single measure for all its grids, volume-based as soon as one grid has more than one
// cell in depth. The seed measured its own sweeps of the reference bed so: its coarsest grid,
// S_c/d_p = 7.41 in Fig. 4 and S_d/S_c = 6.2 in Fig. 8, is the same 11.45 mm volume-based cell
// (S_d = 71.14 mm), one cell deep in the 8 mm bed; area-based it would read 18.5, not 6.2.
#include <string_view>
#include <vector>

#include "solver/core/units.hpp"

namespace cfddem::core {

enum class SizeDims {
  three_d,  // volume based: S = (l_x l_y l_z)^(1/3)
  two_d,    // area based, for 2-D and pseudo-2-D (one cell in depth): S = (l_x l_z)^(1/2)
};

std::string_view to_string(SizeDims dims);

// S_d of a domain or S_c of a cell, by the same rule.
double effective_size(const Length3& lengths, SizeDims dims);

// The rule for one mesh.
SizeDims mesh_size_dims(const Count3& cells);
// Why, in words (summary.json, cfddem-advise).
std::string_view mesh_size_dims_reason(SizeDims dims);
// The rule for a sweep over grids of one domain.
SizeDims sweep_size_dims(const std::vector<Count3>& grids);

// A point of the reference map (seed Fig. 11): x = S_c/d_p (Eq. 17), y = S_d/S_c (Eq. 16).
struct SizeRatios {
  double cell_to_particle = 0;
  double domain_to_cell = 0;
};
SizeRatios size_ratios(const Length3& domain, const Count3& cells, double particle_diameter, SizeDims dims);

}  // namespace cfddem::core
