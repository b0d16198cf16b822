#include "solver/probes/granular_temperature.hpp"

#include <algorithm>
#include <stdexcept>

namespace cfddem::probes {

GranularTemperature granular_temperature(const grid::StructuredGrid& g, const std::vector<core::Vec3>& x,
                                         const std::vector<core::Vec3>& v) {
  if (x.size() != v.size()) throw std::invalid_argument("granular_temperature: positions and velocities differ in size");
  const std::size_t cells = g.cell_count();
  std::vector<int> count(cells, 0);
  std::vector<core::Vec3> sum(cells, core::Vec3::Zero());
  std::vector<core::Real> square(cells, 0);
  for (std::size_t p = 0; p < x.size(); ++p) {
    const auto c = g.locate(x[p]);
    if (!c) continue;
    const std::size_t n = g.linear(*c);
    ++count[n];
    sum[n] += v[p];
    square[n] += v[p].squaredNorm();
  }
  GranularTemperature out{std::vector<core::Real>(cells, 0), 0, 0};
  long weight = 0;
  for (std::size_t n = 0; n < cells; ++n) {
    if (count[n] < 2) continue;
    // <|v - v_mean|^2> = <|v|^2> - |v_mean|^2
    const core::Real k = count[n];
    const core::Real theta = std::max<core::Real>(0, (square[n] / k - (sum[n] / k).squaredNorm()) / 3);
    out.per_cell[n] = theta;
    out.maximum = std::max(out.maximum, theta);
    out.bed_average += theta * k;
    weight += count[n];
  }
  if (weight > 0) out.bed_average /= static_cast<core::Real>(weight);
  return out;
}

}  // namespace cfddem::probes
