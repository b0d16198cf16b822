// The intervals of probe points (probe_point_intervals.hpp) on a grid of one cell, where every
// point samples the cell: the coverage over many seeds of the 95 % intervals of a mean void
// fraction, of a particle velocity that is a ratio of means, and of the particle speed.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/simulation/probe_point_intervals.hpp"

using namespace cfddem;
using core::Vec3;

namespace {

struct Ar1 {  // s_t = phi s_{t-1} + e_t, e ~ N(0, 1), from its stationary law
  Ar1(double decay, std::mt19937_64& source) : phi(decay), rng(source) { state = e(rng) / std::sqrt(1 - phi * phi); }
  double next() {
    const double x = state;
    state = phi * state + e(rng);
    return x;
  }
  double phi, state;
  std::mt19937_64& rng;
  std::normal_distribution<double> e{0.0, 1.0};
};

const grid::StructuredGrid kCell({{0, 0, 0}, {0.01, 0.01, 0.01}}, {1, 1, 1});

scene::Probes one_line() {
  scene::Probes p;
  p.lines.push_back({"across", {0.001, 0.005, 0.005}, {0.009, 0.005, 0.005}, 2, false});
  return p;
}

}  // namespace

TEST_CASE("probe-point intervals cover the void fraction, a ratio of means and the speed 93-97 % of the time",
          "[simulation][intervals][coverage]") {
  // Void fraction 0.6 + 0.02 s; solids fraction 0.3 + 0.02 s'; flux F = v phi + 0.05 s'' per component,
  // so mean(F) / mean(phi) -> v = (0.3, 0, -0.4), speed 0.5. tau_int 19 samples, 10,000 samples per
  // seed: 19 batches of 512.
  const Vec3 v(0.3, 0.0, -0.4);
  const int seeds = 1500;
  int eps_in = 0, w_in = 0, speed_in = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    Ar1 eps_noise(0.9, rng), solids_noise(0.9, rng), fu(0.9, rng), fv(0.9, rng), fw(0.9, rng);
    simulation::ProbePointIntervals intervals(one_line());
    REQUIRE(intervals.points() == 2);
    std::vector<double> eps(1), p(1, 0.0);
    std::vector<Vec3> u(1, Vec3::Zero());
    probes::BinnedSolids solids{{0.0}, {Vec3::Zero()}, {Vec3::Zero()}};
    double eps_sum = 0, phi_sum = 0;
    Vec3 flux_sum = Vec3::Zero();
    for (int t = 0; t < 10000; ++t) {
      eps[0] = 0.6 + 0.02 * eps_noise.next();
      const double phi = 0.3 + 0.02 * solids_noise.next();
      const Vec3 flux = v * phi + 0.05 * Vec3(fu.next(), fv.next(), fw.next());
      solids.volume[0] = phi * kCell.cell_volume();
      solids.volume_velocity[0] = flux * kCell.cell_volume();
      intervals.add(kCell, eps, p, u, solids);
      eps_sum += eps[0];
      phi_sum += phi;
      flux_sum += flux;
    }
    REQUIRE(intervals.batches() == 19);
    REQUIRE(intervals.batch_samples() == 512);
    const auto i = intervals.at(1);
    CHECK(i.pressure == 0.0);  // a constant has no width
    const Vec3 mean_v = flux_sum / phi_sum;
    CHECK(i.particle_speed_mean == Approx(mean_v.norm()).epsilon(1e-9));
    if (std::abs(eps_sum / 10000 - 0.6) <= i.void_fraction) ++eps_in;
    if (std::abs(mean_v[2] - v[2]) <= i.particle_velocity[2]) ++w_in;
    if (std::abs(i.particle_speed_mean - 0.5) <= i.particle_speed) ++speed_in;
  }
  for (const int in : {eps_in, w_in, speed_in}) {
    const double coverage = double(in) / seeds;  // binomial SD 0.0056
    CHECK(coverage > 0.93);
    CHECK(coverage < 0.97);
  }
}

TEST_CASE("a point no particle came near has no particle interval", "[simulation][intervals]") {
  simulation::ProbePointIntervals intervals(one_line());
  std::vector<double> eps{1.0}, p{0.0};
  std::vector<Vec3> u{Vec3::Zero()};
  const probes::BinnedSolids none{{0.0}, {Vec3::Zero()}, {Vec3::Zero()}};
  for (int t = 0; t < 50; ++t) {
    eps[0] = 1.0 - 1e-3 * (t % 7);
    intervals.add(kCell, eps, p, u, none);
  }
  const auto i = intervals.at(0);
  CHECK(i.void_fraction > 0);
  CHECK(std::isnan(i.particle_velocity[0]));
  CHECK(std::isnan(i.particle_speed));
  CHECK(i.particle_speed_mean == 0.0);
}
