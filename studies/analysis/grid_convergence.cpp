#include "studies/analysis/grid_convergence.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace cfddem::analysis {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Celik et al. (2008) Eqs. 3a-3c by fixed-point iteration, which converges for the refinement
// ratios a sweep has (r > 1.1 advised there); none when it does not settle.
double observed_order(double r21, double r32, double eps21, double eps32, double s) {
  const double ratio = std::log(std::abs(eps32 / eps21));
  double p = std::abs(ratio) / std::log(r21);  // q = 0: exact for r21 = r32
  for (int it = 0; it < 500; ++it) {
    const double num = std::pow(r21, p) - s, den = std::pow(r32, p) - s;
    if (!(num > 0 && den > 0)) return kNaN;
    const double next = std::abs(ratio + std::log(num / den)) / std::log(r21);
    if (std::abs(next - p) < 1e-12 * std::max(1.0, p)) return next;
    p = 0.5 * (p + next);  // damped: the plain iteration can cycle at low orders
  }
  return kNaN;
}

}  // namespace

std::string to_string(ConvergenceKind kind) {
  switch (kind) {
    case ConvergenceKind::monotonic: return "monotonic";
    case ConvergenceKind::oscillatory: return "oscillatory";
    case ConvergenceKind::divergent: return "divergent";
    case ConvergenceKind::exact: return "exact";
    case ConvergenceKind::unresolved: return "within noise";
  }
  return "?";
}

GridConvergence grid_convergence(double h1, double h2, double h3, double phi1, double phi2, double phi3) {
  if (!(h1 > 0 && h1 < h2 && h2 < h3)) throw std::invalid_argument("grid_convergence needs 0 < h1 < h2 < h3");
  GridConvergence g;
  g.refinement_fine = h2 / h1;
  g.refinement_coarse = h3 / h2;
  const double eps21 = phi2 - phi1, eps32 = phi3 - phi2;
  g.approximate_relative_error = phi1 != 0 ? std::abs(eps21 / phi1) : kNaN;
  if (eps21 == 0 && eps32 == 0) {
    g.extrapolated = phi1;
    g.note = "the three grids agree exactly";
    return g;
  }
  if (eps21 == 0 || eps32 == 0) {
    g.kind = ConvergenceKind::divergent;
    g.order = g.extrapolated = g.extrapolated_relative_error = g.gci_fine = kNaN;
    g.note = "two grids agree exactly and the third does not: no order can be observed";
    return g;
  }
  const double R = eps21 / eps32;
  g.kind = std::abs(R) >= 1 ? ConvergenceKind::divergent : R > 0 ? ConvergenceKind::monotonic : ConvergenceKind::oscillatory;
  const double s = eps32 / eps21 > 0 ? 1.0 : -1.0;
  g.order = observed_order(g.refinement_fine, g.refinement_coarse, eps21, eps32, s);
  if (!std::isfinite(g.order) || g.kind == ConvergenceKind::divergent) {
    g.extrapolated = g.extrapolated_relative_error = g.gci_fine = kNaN;
    g.note = g.kind == ConvergenceKind::divergent ? "the differences grow with refinement: no extrapolation"
                                                  : "the observed order does not settle";
    return g;
  }
  const double rp = std::pow(g.refinement_fine, g.order);
  g.extrapolated = (rp * phi1 - phi2) / (rp - 1);
  g.extrapolated_relative_error = std::abs((g.extrapolated - phi1) / g.extrapolated);
  g.gci_fine = 1.25 * g.approximate_relative_error / (rp - 1);
  if (g.kind == ConvergenceKind::oscillatory)
    g.note = "oscillatory: the GCI of an oscillating sequence is only indicative (Celik et al. 2008)";
  return g;
}

namespace {

// False only when the half-width is known and the difference lies inside it.
bool resolved(const GridValue& a, const GridValue& b) {
  const double w = std::hypot(a.half_width, b.half_width);
  return !(std::abs(b.phi - a.phi) <= w);
}

}  // namespace

GridConvergence grid_convergence(const GridValue& fine, const GridValue& middle, const GridValue& coarse) {
  auto g = grid_convergence(fine.h, middle.h, coarse.h, fine.phi, middle.phi, coarse.phi);
  if (g.kind == ConvergenceKind::exact || (resolved(fine, middle) && resolved(middle, coarse))) return g;
  g.kind = ConvergenceKind::unresolved;
  g.order = g.extrapolated = g.extrapolated_relative_error = g.gci_fine = kNaN;
  g.note = "a difference between grids lies within its 95 % sampling interval: no order can be observed";
  return g;
}

}  // namespace cfddem::analysis
