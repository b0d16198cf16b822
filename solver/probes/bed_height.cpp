#include "solver/probes/bed_height.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cfddem::probes {

core::Real bed_height(const std::vector<core::Vec3>& x, core::Real radius, core::Real floor_z, core::Real q) {
  if (x.empty()) return 0;
  if (!(q > 0 && q <= 1)) throw std::invalid_argument("bed_height: quantile must lie in (0, 1]");
  std::vector<core::Real> z(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) z[i] = x[i][2];
  // The smallest height with at least q of the centres at or below it.
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<core::Real>(z.size()))) - 1;
  std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(k), z.end());
  return z[k] + radius - floor_z;
}

}  // namespace cfddem::probes
