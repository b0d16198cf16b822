#pragma once
// Discretisation uncertainty of a quantity computed on three systematically refined grids: the
// grid convergence index (Roache 1994) by the procedure of Celik, Ghia, Roache, Freitas, Coleman &
// Raad (2008), "Procedure for estimation and reporting of uncertainty due to discretization in CFD
// applications", J. Fluids Eng. 130, 078001, Eqs. 1-10:
//   r21 = h2 / h1, r32 = h3 / h2 (h1 the finest), eps21 = phi2 - phi1, eps32 = phi3 - phi2,
//   s = sign(eps32 / eps21), p = |ln|eps32 / eps21| + q(p)| / ln r21,
//   q(p) = ln((r21^p - s) / (r32^p - s)),
//   phi_ext = (r21^p phi1 - phi2) / (r21^p - 1), e_a = |(phi1 - phi2) / phi1|,
//   e_ext = |(phi_ext - phi1) / phi_ext|, GCI_fine = 1.25 e_a / (r21^p - 1).
// The kind of convergence follows the ratio R = eps21 / eps32 (Stern, Wilson, Coleman & Paterson
// 2001): 0 < R < 1 monotonic, -1 < R < 0 oscillatory, |R| >= 1 divergent. CFD-DEM statistics often
// do not converge monotonically; the kind is part of the answer, not an error.
//
// A sweep's statistics carry sampling noise, and Celik et al.'s procedure assumes differences that
// are the grid's. Where each grid's value comes with a 95 % half-width, a difference phi_j - phi_i
// no larger than the half-width of the difference, sqrt(w_i^2 + w_j^2), is not resolved from the
// noise; when either difference is unresolved no order can be observed (the kind is `unresolved`)
// and nothing is extrapolated, whatever the signs say: the observed order of noisy data is
// meaningless (Eca & Hoekstra 2014, J. Comput. Phys. 262, 104-130, on scatter in grid studies).
#include <string>

namespace cfddem::analysis {

enum class ConvergenceKind { monotonic, oscillatory, divergent, exact, unresolved };

struct GridConvergence {
  ConvergenceKind kind = ConvergenceKind::exact;
  double refinement_fine = 0, refinement_coarse = 0;  // r21, r32
  double order = 0;                      // observed p (NaN when it cannot be solved for)
  double extrapolated = 0;               // phi_ext^21
  double approximate_relative_error = 0;   // e_a^21
  double extrapolated_relative_error = 0;  // e_ext^21
  double gci_fine = 0;                   // GCI_fine^21, relative
  std::string note;                      // why a figure is missing
};

std::string to_string(ConvergenceKind kind);

// h: a representative cell size per grid, finest first (h1 < h2 < h3); phi the quantity on each.
// Throws std::invalid_argument unless 0 < h1 < h2 < h3.
GridConvergence grid_convergence(double h1, double h2, double h3, double phi1, double phi2, double phi3);

// The value and its 95 % half-width on one grid (NaN half-width: not known).
struct GridValue {
  double h, phi, half_width;
};

// As above, but `unresolved` where a difference lies within its 95 % half-width; a NaN half-width
// counts as resolved, so values without intervals are judged as the plain overload judges them.
GridConvergence grid_convergence(const GridValue& fine, const GridValue& middle, const GridValue& coarse);

}  // namespace cfddem::analysis
