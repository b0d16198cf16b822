#pragma once
// Effective sizes of the seed's Eq. 14 and the note under its Table 4. Axes: x width,
// y depth (the thin axis of a pseudo-2-D bed), z vertical.
#include <string_view>

#include "solver/core/units.hpp"

namespace cfddem::refmap {

enum class Dims {
  three_d,  // volume based: S = (l_x l_y l_z)^(1/3)
  two_d,    // area based, for 2-D and pseudo-2-D (one cell in depth): S = (l_x l_z)^(1/2)
};

std::string_view to_string(Dims dims);

// S_d of a domain or S_c of a cell, by the same rule.
double effective_size(const core::Length3& lengths, Dims dims);

// A point of the reference map (Fig. 11): x = S_c/d_p (Eq. 17), y = S_d/S_c (Eq. 16).
struct MapPoint {
  double cell_to_particle;
  double domain_to_cell;
  double alpha() const { return cell_to_particle * domain_to_cell; }  // Eq. 18: alpha = x y
};

// Aspect ratio of a cell, largest edge over smallest; the depth edge is ignored in 2-D.
double aspect_ratio(const core::Length3& cell, Dims dims);

}  // namespace cfddem::refmap
