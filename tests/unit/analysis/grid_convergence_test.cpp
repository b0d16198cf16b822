// The grid convergence index against the worked example of Celik et al. (2008), Table 1, and
// against sequences with a known order and limit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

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

TEST_CASE("differences within the 95 % intervals are unresolved, not an order", "[analysis][gci]") {
  // Campaign 3's SD of p(45 mm) at S_c/d_p 1.75, 2.31 and 3.31 (reports/generated/campaigns_adaptive):
  // the plain procedure calls it oscillatory and extrapolates to a negative SD at p = 0.21.
  const auto plain = grid_convergence(1.75, 2.31, 3.31, 77.1, 87.9, 76.2);
  CHECK(plain.kind == ConvergenceKind::oscillatory);
  CHECK(plain.extrapolated < 0);
  const auto noisy = grid_convergence({1.75, 77.1, 9.4}, {2.31, 87.9, 12.2}, {3.31, 76.2, 8.2});
  CHECK(noisy.kind == ConvergenceKind::unresolved);
  CHECK(std::isnan(noisy.order));
  CHECK(std::isnan(noisy.extrapolated));
  CHECK(std::isnan(noisy.gci_fine));
  CHECK_FALSE(noisy.note.empty());
  // One difference inside its interval is enough: 1.0 apart with half-widths 0.6 each (hypot 0.85) is
  // resolved, 0.8 apart is not.
  CHECK(grid_convergence({1, 10.0, 0.6}, {2, 11.0, 0.6}, {4, 15.0, 0.6}).kind == ConvergenceKind::monotonic);
  CHECK(grid_convergence({1, 10.0, 0.6}, {2, 10.8, 0.6}, {4, 15.0, 0.6}).kind == ConvergenceKind::unresolved);
}

TEST_CASE("resolved differences and unknown intervals give the plain procedure's answer", "[analysis][gci]") {
  const auto phi = [](double x) { return 3.0 + 0.2 * x * x; };
  const auto plain = grid_convergence(1, 2, 4, phi(1), phi(2), phi(4));
  for (const double w : {0.01, std::nan("")}) {
    const auto g = grid_convergence({1, phi(1), w}, {2, phi(2), w}, {4, phi(4), w});
    CHECK(g.kind == plain.kind);
    CHECK(g.order == Approx(plain.order).epsilon(1e-12));
    CHECK(g.gci_fine == Approx(plain.gci_fine).epsilon(1e-12));
  }
}

TEST_CASE("Monte Carlo: pure noise is called unresolved at least 95 % of the time", "[analysis][gci]") {
  // No grid effect, each grid's value a normal sample of SD sigma with the exact half-width 1.96 sigma:
  // each difference falls inside its interval with probability 0.95, so at least one of the two does
  // with probability >= 0.95. With a grid effect 20 sigma per step the order p = 2 comes back.
  std::mt19937_64 rng(20261224);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = 20000;
  int unresolved = 0;
  for (int i = 0; i < n; ++i) {
    const auto g = grid_convergence({1, 50 + noise(rng), 1.96}, {2, 50 + noise(rng), 1.96}, {4, 50 + noise(rng), 1.96});
    unresolved += g.kind == ConvergenceKind::unresolved;
  }
  CHECK(unresolved / double(n) > 0.95 - 3 * std::sqrt(0.95 * 0.05 / n));
  std::vector<double> orders;
  for (int i = 0; i < 2001; ++i) {
    const auto value = [&](double h) { return 50 + 20.0 / 3 * h * h + noise(rng); };  // steps 20 and 80 sigma
    const auto g = grid_convergence({1, value(1), 1.96}, {2, value(2), 1.96}, {4, value(4), 1.96});
    REQUIRE(g.kind == ConvergenceKind::monotonic);
    orders.push_back(g.order);
  }
  std::nth_element(orders.begin(), orders.begin() + 1000, orders.end());
  CHECK(orders[1000] == Approx(2.0).margin(0.02));
}
