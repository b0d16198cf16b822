// The grid convergence index against the worked example of Celik et al. (2008), Table 1, and
// against sequences with a known order and limit.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

#include "studies/analysis/grid_convergence.hpp"

using namespace cfddem::analysis;

TEST_CASE("Celik et al. (2008) Table 1: 18000, 8000 and 4500 cells", "[analysis][gci]") {
  // r21 = 1.5, r32 = 1.333; phi = 6.063, 5.972, 5.863 (finest first). Published: p = 1.53,
  // phi_ext = 6.1685, e_a = 1.5 %, e_ext = 1.7 %, GCI_fine = 2.17 %, to the digits printed.
  const auto g = grid_convergence(1.0, 1.5, 1.5 * 1.333, 6.063, 5.972, 5.863);
  CHECK(g.kind == ConvergenceKind::monotonic);
  CHECK(g.order == Approx(1.53).margin(0.01));
  CHECK(g.extrapolated == Approx(6.1685).margin(0.0005));
  CHECK(g.approximate_relative_error == Approx(0.015).margin(0.0005));
  CHECK(g.extrapolated_relative_error == Approx(0.017).margin(0.0005));
  CHECK(g.gci_fine == Approx(0.0217).margin(0.0005));
}

TEST_CASE("a sequence phi = phi0 + C h^p gives back p, phi0 and the exact GCI", "[analysis][gci]") {
  for (const double p : {1.0, 2.0, 2.7})
    for (const auto& h : {std::array<double, 3>{1, 2, 4}, std::array<double, 3>{1, 1.5, 2.7}}) {
      const auto phi = [&](double x) { return 3.0 + 0.2 * std::pow(x, p); };
      INFO("p = " << p << ", h = " << h[0] << ", " << h[1] << ", " << h[2]);
      const auto g = grid_convergence(h[0], h[1], h[2], phi(h[0]), phi(h[1]), phi(h[2]));
      CHECK(g.kind == ConvergenceKind::monotonic);
      CHECK(g.order == Approx(p).epsilon(1e-9));
      CHECK(g.extrapolated == Approx(3.0).epsilon(1e-9));
      // GCI = 1.25 |phi1 - phi2| / phi1 / (r21^p - 1) = 1.25 x the true relative error of phi1
      CHECK(g.gci_fine == Approx(1.25 * (phi(h[0]) - 3.0) / phi(h[0])).epsilon(1e-9));
    }
}

TEST_CASE("oscillating, diverging and flat sequences are named as such", "[analysis][gci]") {
  const auto osc = grid_convergence(1, 2, 4, 10.0, 10.4, 9.2);  // R = 0.4 / -1.2
  CHECK(osc.kind == ConvergenceKind::oscillatory);
  CHECK(std::isfinite(osc.order));
  CHECK_FALSE(osc.note.empty());
  const auto div = grid_convergence(1, 2, 4, 10.0, 11.0, 11.5);  // the fine step is the larger
  CHECK(div.kind == ConvergenceKind::divergent);
  CHECK(std::isnan(div.gci_fine));
  const auto flat = grid_convergence(1, 2, 4, 5.0, 5.0, 5.0);
  CHECK(flat.kind == ConvergenceKind::exact);
  CHECK(flat.gci_fine == 0.0);
  CHECK_THROWS_AS(grid_convergence(2, 1, 4, 1, 2, 3), std::invalid_argument);
}
