#include <catch2/catch.hpp>

#include <random>

#include "solver/probes/bed_height.hpp"
#include "solver/probes/cross_section.hpp"
#include "solver/probes/granular_temperature.hpp"

using namespace cfddem;
using core::Vec3;

namespace {
const grid::StructuredGrid kGrid({{0, 0, 0}, {0.09, 0.008, 0.5}}, {9, 2, 50});

// A field linear in z with noise across x-y that averages out of every layer.
std::vector<core::Real> layered(core::Real base, core::Real gradient) {
  std::vector<core::Real> f(kGrid.cell_count());
  for (std::size_t n = 0; n < f.size(); ++n) {
    const auto c = kGrid.ijk(n);
    const core::Real zero_mean = (c[0] - 4) * 3.0 + (c[1] == 0 ? 1.0 : -1.0);
    f[n] = base + gradient * kGrid.centre_position(2, c[2]) + zero_mean;
  }
  return f;
}
}  // namespace

TEST_CASE("cross-section averages are exact for fields linear in height", "[probes]") {
  // Hydrostatic-like pressure: 531 Pa at the floor falling 1000 Pa/m.
  const auto p = layered(531.0, -1000.0);
  for (const core::Real z : {0.005, 0.045, 0.2, 0.4949}) {  // centres span 5 to 495 mm
    CHECK(probes::cross_section_average(kGrid, p, z) == Approx(531.0 - 1000.0 * z).epsilon(1e-12));
  }
  // Below the first centre and above the last: the nearest layer.
  CHECK(probes::cross_section_average(kGrid, p, 0.001) == Approx(531.0 - 1000.0 * 0.005));
  CHECK(probes::cross_section_average(kGrid, p, 0.5) == Approx(531.0 - 1000.0 * 0.495));
}

TEST_CASE("point probes read the holding cell, extremes scan the field", "[probes]") {
  const auto f = layered(0.0, 1.0);
  CHECK(probes::cell_value_at(kGrid, f, {0.045, 0.002, 0.045}) == Approx(0.045 + 0.0 + 1.0));
  const auto e = probes::extremes(f);
  CHECK(e.minimum == Approx(0.005 - 12.0 - 1.0));
  CHECK(e.maximum == Approx(0.495 + 12.0 + 1.0));
  CHECK_THROWS_AS(probes::cell_value_at(kGrid, f, {0.1, 0, 0}), std::invalid_argument);
}

TEST_CASE("granular temperature is the variance of velocity fluctuations per cell", "[probes]") {
  // Two particles in one cell with v = +-a along x: Theta = a^2 / 3. One lone particle: no temperature.
  const std::vector<Vec3> x{{0.001, 0.001, 0.001}, {0.002, 0.001, 0.002}, {0.05, 0.005, 0.3}};
  const std::vector<Vec3> v{{0.3 + 1.0, 0, 2.0}, {0.3 - 1.0, 0, 2.0}, {5, 5, 5}};
  const auto t = probes::granular_temperature(kGrid, x, v);
  CHECK(t.maximum == Approx(1.0 / 3.0).epsilon(1e-12));
  CHECK(t.per_cell[kGrid.linear(0, 0, 0)] == Approx(1.0 / 3.0));
  CHECK(t.per_cell[kGrid.linear(kGrid.locate(x[2]).value())] == 0.0);
  CHECK(t.bed_average == Approx(1.0 / 3.0));
  // Gaussian fluctuations of SD s in every direction: Theta -> s^2 (Monte Carlo, 20000 samples, 3 % bound).
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 0.2);
  std::vector<Vec3> xs, vs;
  for (int i = 0; i < 20000; ++i) {
    xs.emplace_back(0.001, 0.001, 0.001);
    vs.emplace_back(n(rng) + 1.0, n(rng), n(rng) - 0.5);
  }
  CHECK(probes::granular_temperature(kGrid, xs, vs).maximum == Approx(0.04).epsilon(0.03));
}

TEST_CASE("bed height is the centre quantile plus a radius", "[probes]") {
  std::vector<Vec3> x;
  for (int i = 1; i <= 100; ++i) x.emplace_back(0.01, 0.004, 0.001 * i);  // z = 1..100 mm
  CHECK(probes::bed_height(x, 0.0007725, 0.0) == Approx(0.095 + 0.0007725));
  CHECK(probes::bed_height(x, 0.0, 0.0, 1.0) == Approx(0.100));
  CHECK(probes::bed_height({}, 0.001, 0.0) == 0.0);
}
