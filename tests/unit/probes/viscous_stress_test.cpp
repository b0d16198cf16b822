// div tau_f of seed Eq. A2 (lambda = 0) against closed-form fields: mu (lap u + grad(div u) / 3).
#include <catch2/catch.hpp>

#include <functional>

#include "solver/probes/viscous_stress.hpp"

using namespace cfddem;
using core::Index3;
using core::Vec3;

namespace {
const grid::StructuredGrid kGrid({{0, 0, 0}, {0.06, 0.05, 0.14}}, {6, 5, 7});
constexpr double kMu = 1.8e-5;

std::vector<Vec3> sampled(const std::function<Vec3(const Vec3&)>& u, const grid::StructuredGrid& g = kGrid) {
  std::vector<Vec3> f(g.cell_count());
  for (std::size_t n = 0; n < f.size(); ++n) f[n] = u(g.cell_centre(g.ijk(n)));
  return f;
}

// Every cell, the ends included (the shifted stencils are exact for quadratics too).
void check_everywhere(const std::vector<Vec3>& field, const Vec3& expected) {
  for (std::size_t n = 0; n < kGrid.cell_count(); ++n) {
    const Vec3 got = probes::viscous_stress_divergence(kGrid, field, kMu, kGrid.ijk(n));
    CHECK((got - expected).norm() <= 1e-9 * (expected.norm() + kMu));
  }
}
}  // namespace

TEST_CASE("a shear profile u = (a y^2, 0, 0) gives div tau = (2 a mu, 0, 0)", "[probes][viscous]") {
  const double a = 300.0;
  check_everywhere(sampled([&](const Vec3& x) { return Vec3(a * x.y() * x.y(), 0, 0); }), Vec3(2 * a * kMu, 0, 0));
}

TEST_CASE("a compressive profile u = (a x^2, 0, 0) adds grad(div u) / 3: (8/3 a mu, 0, 0)", "[probes][viscous]") {
  const double a = 50.0;
  check_everywhere(sampled([&](const Vec3& x) { return Vec3(a * x.x() * x.x(), 0, 0); }),
                   Vec3(8.0 / 3.0 * a * kMu, 0, 0));
}

TEST_CASE("a mixed profile u = (0, b x y, 0) gives div tau = (b mu / 3, 0, 0)", "[probes][viscous]") {
  const double b = 40.0;
  check_everywhere(sampled([&](const Vec3& x) { return Vec3(0, b * x.x() * x.y(), 0); }), Vec3(b * kMu / 3, 0, 0));
}

TEST_CASE("a linear velocity field has no viscous stress divergence", "[probes][viscous]") {
  check_everywhere(sampled([](const Vec3& x) { return Vec3(1 + 2 * x.x() - x.z(), 3 * x.y(), 0.9 + 5 * x.x()); }),
                   Vec3::Zero());
}

TEST_CASE("an axis of two cells does not resolve a second derivative along itself", "[probes][viscous]") {
  const grid::StructuredGrid thin({{0, 0, 0}, {0.06, 0.008, 0.14}}, {6, 2, 7});
  const auto u = sampled([](const Vec3& x) { return Vec3(300 * x.y() * x.y(), 0, 0); }, thin);
  CHECK(probes::viscous_stress_divergence(thin, u, kMu, {2, 0, 3}).norm() == 0.0);
}
