#pragma once
// The background mesh of an MFiX project, one axis at a time, from the keywords of MFiX's
// model/init_namelist.f ("Geometry and Discretization"): the box x_min..x_max (or the legacy
// xlength from 0) with imax cells, uniform, or of the widths dx(0..imax-1), or stretched by
// control points as model/cartesian_grid/check_data_cartesian.f builds them
// (GET_DXYZ_FROM_CONTROL_POINTS, and the GUI's mfixgui/mesh.py for the indices): segment n
// (1-based) ends at cpx(n-1), holds ncx(n) cells whose widths grow geometrically by the expansion
// ratio erx(n) = last / first, or start (first_dx(n) > 0) or end (last_dx(n) > 0) at a given
// width, or (negative) match the neighbouring segment's adjacent width.
#include <vector>

#include "studies/casemesh/mfix_keywords.hpp"

namespace cfddem::casemesh {

struct MfixAxis {
  char name;                   // 'x', 'y' or 'z', as MFiX names it
  double lower = 0;            // m
  std::vector<double> widths;  // m, from lower up
  double upper() const;
};

// Throws core::InputError naming the keyword (file:line key) for a box, count or widths that
// are missing or disagree.
MfixAxis mfix_axis(const MfixKeywords& keywords, char axis);

// The widths of `cells` cells filling `length` with last / first = `expansion`: a geometric
// series of ratio r = expansion^(1 / (cells - 1)), the first width length (1 - r) / (1 - r^cells).
std::vector<double> segment_widths(double length, int cells, double expansion);

// The ratio r of the geometric series of `cells` widths filling `length` whose first width is
// `first` (r > 1 when first < length / cells); by bisection, to a relative 1e-13.
double ratio_for_first_width(double length, int cells, double first);

}  // namespace cfddem::casemesh
