// Kernel smoothing (solver/void_fraction/kernel_smoothing.hpp): the triweight's closed-form cell
// integrals against quadrature, exact answers for symmetric placements and a wall's mirror, and a
// smoothing that stays one on cells larger than the bandwidth (a centre-sampled kernel gave PCM).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/void_fraction/kernel_smoothing.hpp"
#include "solver/void_fraction/particle_mapper.hpp"
#include "solver/void_fraction/sphere_box_overlap.hpp"

using namespace cfddem::void_fraction;
using cfddem::core::Real;
using cfddem::core::Vec3;
using cfddem::grid::StructuredGrid;

namespace {

Real triweight(Real t) { return std::abs(t) < 1 ? 35.0 / 32.0 * std::pow(1 - t * t, 3) : 0.0; }

// 4-point Gauss-Legendre over [a, b] clipped to the support [-1, 1]: exact (to round-off) for the
// degree-6 polynomial, an oracle independent of the closed-form antiderivative.
Real gauss(Real a, Real b) {
  a = std::max(a, Real(-1));
  b = std::min(b, Real(1));
  if (b <= a) return 0;
  constexpr Real node[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  constexpr Real weight[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  const Real mid = 0.5 * (a + b), half = 0.5 * (b - a);
  Real s = 0;
  for (int q = 0; q < 4; ++q) s += weight[q] * triweight(mid + half * node[q]);
  return s * half;
}

// The entries of one particle, as (cell, volume).
std::vector<std::pair<std::size_t, Real>> entries(const StructuredGrid& g, const Vec3& centre, Real radius,
                                                  Real support = 1.5) {
  WeightBuffer buffer;
  KernelSmoothing(support).map(CellLocator(g), centre, radius, buffer);
  std::vector<std::pair<std::size_t, Real>> out;
  for (std::size_t e = 0; e < buffer.cells.size(); ++e) out.emplace_back(buffer.cells[e], buffer.volumes[e]);
  return out;
}

}  // namespace

TEST_CASE("the triweight's cell integrals are its closed form: unit mass, halves, Gauss quadrature", "[void_fraction][kernel]") {
  CHECK(triweight_integral(-1, 1) == Approx(1.0).epsilon(1e-15));
  CHECK(triweight_integral(-1, 0) == Approx(0.5).epsilon(1e-15));
  CHECK(triweight_integral(-7, 9) == Approx(1.0).epsilon(1e-15));  // beyond the support: nothing more
  std::mt19937 rng(5);
  std::uniform_real_distribution<Real> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Real a = u(rng), b = u(rng);
    if (a > b) std::swap(a, b);
    CHECK(std::abs(triweight_integral(a, b) - gauss(a, b)) < 1e-15);
  }
}

TEST_CASE("a particle amid a large cell keeps its volume there, and one on a face splits it evenly", "[void_fraction][kernel]") {
  const StructuredGrid g({{0, 0, 0}, {0.05, 0.05, 0.05}}, {5, 5, 5});  // 10 mm cells, h = 2.3 mm
  const Real r = 0.7725e-3, v = sphere_volume(r);
  const auto whole = entries(g, {0.025, 0.025, 0.025}, r);
  REQUIRE(whole.size() == 1);
  CHECK(whole[0].first == g.linear(2, 2, 2));
  CHECK(whole[0].second == Approx(v).epsilon(1e-15));
  const auto split = entries(g, {0.02, 0.025, 0.025}, r);  // on the face between cells 1 and 2 in x
  REQUIRE(split.size() == 2);
  CHECK(split[0].second == split[1].second);
  CHECK(split[0].second + split[1].second == Approx(v).epsilon(1e-15));
}

TEST_CASE("at a wall the kernel beyond it is mirrored back: shares as Gauss quadrature of the image sum", "[void_fraction][kernel]") {
  // 1 mm cells along x; the centre 0.4 mm from the wall x = 0, h = 2.3175 mm.
  const StructuredGrid g({{0, 0, 0}, {0.02, 0.05, 0.05}}, {20, 5, 5});
  const Real r = 0.7725e-3, h = 1.5 * 2 * r, c = 0.4e-3, v = sphere_volume(r);
  const auto e = entries(g, {c, 0.025, 0.025}, r);
  Real total = 0;
  for (const auto& [cell, volume] : e) {
    const int i = static_cast<int>(cell % 20);
    const Real a = i * 1e-3, b = (i + 1) * 1e-3;
    const Real expected = gauss((a - c) / h, (b - c) / h) + gauss((a + c) / h, (b + c) / h);
    INFO("cell " << i);
    CHECK(std::abs(volume / v - expected) < 1e-14);
    total += volume;
  }
  CHECK(total == Approx(v).epsilon(1e-14));
  CHECK(e.size() == 3);  // x from 0 to 2.72 mm
}

TEST_CASE("on cells larger than the bandwidth the kernel still smooths: a particle near a face shares", "[void_fraction][kernel]") {
  const Real r = 0.7725e-3, dp = 2 * r;
  const StructuredGrid g({{0, 0, 0}, {0.0236, 0.0236, 0.0236}}, {4, 4, 4});  // S_c/d_p = 3.82
  const Real face = g.face_position(0, 2);
  const auto e = entries(g, {face - 0.2 * dp, 0.5 * g.spacing(1) + 0.0059, 0.5 * g.spacing(2) + 0.0059}, r);
  // Two cells in x, the particle's own and the one beyond the face (PCM would give one).
  REQUIRE(e.size() == 2);
  const Real beyond = (e[0].first == g.linear(2, 1, 1) ? e[0] : e[1]).second / sphere_volume(r);
  CHECK(beyond == Approx(triweight_integral(0.2 / 1.5, 1)).epsilon(1e-12));
  CHECK(beyond > 0.1);
}
