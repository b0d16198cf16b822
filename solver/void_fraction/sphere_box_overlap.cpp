#include "solver/void_fraction/sphere_box_overlap.hpp"

#include <algorithm>
#include <cmath>

namespace cfddem::void_fraction {

Real sphere_box_volume(Real r, const Vec3& lo, const Vec3& hi) noexcept {
  Real v = 0;
  for (int s = 0; s < 8; ++s) {
    const Real a = (s & 1) ? hi[0] : lo[0];
    const Real b = (s & 2) ? hi[1] : lo[1];
    const Real c = (s & 4) ? hi[2] : lo[2];
    const int upper = ((s & 1) != 0) + ((s & 2) != 0) + ((s & 4) != 0);
    v += (upper % 2 == 0 ? 1 : -1) * orthant_volume(r, a, b, c);
  }
  return std::max(v, Real(0));
}

}  // namespace cfddem::void_fraction
