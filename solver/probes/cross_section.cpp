#include "solver/probes/cross_section.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace cfddem::probes {

namespace {

Real layer_mean(const grid::StructuredGrid& g, const std::vector<Real>& f, int k) {
  Real sum = 0;
  for (int j = 0; j < g.cells(1); ++j)
    for (int i = 0; i < g.cells(0); ++i) sum += f[g.linear(i, j, k)];
  return sum / static_cast<Real>(g.cells(0) * g.cells(1));
}

void check(const grid::StructuredGrid& g, const std::vector<Real>& f) {
  if (f.size() != g.cell_count()) throw std::invalid_argument("probe: field size differs from the grid's cell count");
}

}  // namespace

Real cross_section_average(const grid::StructuredGrid& g, const std::vector<Real>& f, Real z) {
  check(g, f);
  const Real s = (z - g.box().lo[2]) / g.spacing(2) - Real(0.5);  // in units of layers from the first centre
  const int last = g.cells(2) - 1;
  if (s <= 0) return layer_mean(g, f, 0);
  if (s >= last) return layer_mean(g, f, last);
  const int k = static_cast<int>(std::floor(s));
  const Real w = s - k;
  return (1 - w) * layer_mean(g, f, k) + w * layer_mean(g, f, k + 1);
}

Real cell_value_at(const grid::StructuredGrid& g, const std::vector<Real>& f, const Vec3& p) {
  check(g, f);
  const auto cell = g.locate(p);
  if (!cell) throw std::invalid_argument("probe: point outside the domain");
  return f[g.linear(*cell)];
}

Extremes extremes(const std::vector<Real>& f) {
  if (f.empty()) throw std::invalid_argument("probe: empty field");
  const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
  return {*lo, *hi};
}

}  // namespace cfddem::probes
