#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>

#include "solver/void_fraction/particle_mapper.hpp"
#include "tests/unit/void_fraction/ball_box_oracle.hpp"

using namespace cfddem::void_fraction;
using cfddem::grid::Box;
using cfddem::grid::StructuredGrid;

namespace {

const double kPi = std::acos(-1.0);

double cap(double r, double l) { return kPi * l * l * (r - l / 3); }  // seed Table 1 B, cap of height l

// Volume per cell (i, j, k) of one particle mapped with the exact method.
std::map<cfddem::core::Index3, double> exact_cells(const StructuredGrid& g, const Vec3& c, double r, double* outside) {
  const std::vector<Vec3> centres{c};
  const std::vector<Real> radii{r};
  CellWeights w;
  ParticleMapper mapper(1);
  mapper.map(ExactOverlap{}, g, {centres, radii}, w);
  std::map<cfddem::core::Index3, double> cells;
  for (std::size_t e = w.begin(0); e < w.end(0); ++e) cells[g.ijk(w.cells[e])] += w.volumes[e];
  if (outside) *outside = w.outside_volumes[0];
  return cells;
}

// Seed Table 1 segment area A_BQC(z) of the disc slice beyond x > l0, y > l1, and its
// one-plane version (the circular segment beyond x > l0), integrated numerically.
double seed_segment(double r, double l0, double l1, double z) {
  const double rho2 = r * r - z * z, rho = std::sqrt(std::max(rho2, 0.0));
  if (l0 * l0 + l1 * l1 >= rho2) return 0.0;
  return 0.5 * (kPi / 2 - std::asin(l0 / rho) - std::asin(l1 / rho)) * rho2 - 0.5 * l0 * std::sqrt(rho2 - l0 * l0) -
         0.5 * l1 * std::sqrt(rho2 - l1 * l1) + l0 * l1;
}
double seed_one_plane(double r, double l0, double z) {
  const double rho2 = r * r - z * z;
  if (l0 * l0 >= rho2) return 0.0;
  const double rho = std::sqrt(rho2);
  return rho2 * std::acos(l0 / rho) - l0 * std::sqrt(rho2 - l0 * l0);
}
double integrate(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a), fm = f(0.5 * (a + b)), fb = f(b);
  return oracle::simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), 1e-14, 50);
}

// A grid whose faces x = fx, y = fy, z = fz pass near the centre c (unit cells of size s).
StructuredGrid grid_with_faces(double fx, double fy, double fz, double s) {
  return StructuredGrid(Box{{fx - 3 * s, fy - 3 * s, fz - 3 * s}, {fx + 3 * s, fy + 3 * s, fz + 3 * s}}, {6, 6, 6});
}

}  // namespace

TEST_CASE("Table 1 A and B: inside one cell, or cut by one face with the cap pi l^2 (r - l/3)", "[void_fraction][exact]") {
  const double r = 0.7725e-3, s = 3.68e-3;
  const StructuredGrid g = grid_with_faces(0, 0, 0, s);
  auto a = exact_cells(g, Vec3(s / 2, s / 2, s / 2), r, nullptr);
  REQUIRE(a.size() == 1);
  CHECK(a.begin()->second == Approx(4.0 / 3.0 * kPi * r * r * r).epsilon(1e-14));
  for (double d : {0.1 * r, 0.5 * r, 0.9 * r}) {  // centre at distance d below the face z = 0
    auto b = exact_cells(g, Vec3(s / 2, s / 2, -d), r, nullptr);
    REQUIRE(b.size() == 2);
    CHECK(b.at({3, 3, 3}) == Approx(cap(r, r - d)).epsilon(1e-12));
    CHECK(b.at({3, 3, 2}) == Approx(4.0 / 3.0 * kPi * r * r * r - cap(r, r - d)).epsilon(1e-12));
  }
}

TEST_CASE("Table 1 C: a particle cut by two perpendicular faces (edge)", "[void_fraction][exact]") {
  const double r = 1.0, s = 3.0;
  const StructuredGrid g = grid_with_faces(0, 0, 0, s);
  for (auto [l0, l1] : {std::pair{0.3, 0.4}, {0.6, 0.7}, {0.05, 0.9}}) {
    // Centre at (-l0, -l1): faces x = 0 and y = 0 at distances l0, l1 (seed f0, f1).
    auto cells = exact_cells(g, Vec3(-l0, -l1, s / 2), r, nullptr);
    const double hE = l0 * l0 + l1 * l1 < r * r ? std::sqrt(r * r - l0 * l0 - l1 * l1) : 0.0;
    const double c2 = hE > 0 ? 2 * integrate([&](double z) { return seed_segment(r, l0, l1, z); }, 0, hE) : 0.0;
    INFO("l0 = " << l0 << ", l1 = " << l1 << (hE > 0 ? " (C-I)" : " (C-II)"));
    CHECK((cells.count({3, 3, 3}) ? cells.at({3, 3, 3}) : 0.0) == Approx(c2).margin(1e-12));
    CHECK(cells.at({3, 2, 3}) == Approx(cap(r, r - l0) - c2).epsilon(1e-11));
    CHECK(cells.at({2, 3, 3}) == Approx(cap(r, r - l1) - c2).epsilon(1e-11));
    CHECK(cells.at({2, 2, 3}) == Approx(4.0 / 3.0 * kPi - cap(r, r - l0) - cap(r, r - l1) + c2).epsilon(1e-11));
  }
}

TEST_CASE("Table 1 D: a particle cut by three faces (corner)", "[void_fraction][exact]") {
  const double r = 1.0, s = 3.0, l0 = 0.3, l1 = 0.25, hQ = 0.35;
  const StructuredGrid g = grid_with_faces(0, 0, 0, s);
  auto cells = exact_cells(g, Vec3(-l0, -l1, -hQ), r, nullptr);
  REQUIRE(cells.size() == 8);
  const double hE = std::sqrt(r * r - l0 * l0 - l1 * l1);
  // Seed D-I: V_c6 = int_hQ^hE A_BQC dz (beyond all three faces); V_E-BQC-F = 2 int_0^hE A_BQC dz.
  const double c6 = integrate([&](double z) { return seed_segment(r, l0, l1, z); }, hQ, hE);
  const double edge_xy = 2 * integrate([&](double z) { return seed_segment(r, l0, l1, z); }, 0, hE);
  // Beyond x = l0 and z = hQ but not y = l1: one-plane segment minus the two-plane one.
  const double c7 = integrate([&](double z) { return seed_one_plane(r, l0, z) - seed_segment(r, l0, l1, z); }, hQ,
                              std::sqrt(r * r - l0 * l0));
  const double c5 = integrate([&](double z) { return seed_one_plane(r, l1, z) - seed_segment(r, l1, l0, z); }, hQ,
                              std::sqrt(r * r - l1 * l1));
  const double c4 = cap(r, r - hQ) - c5 - c6 - c7;
  CHECK(cells.at({3, 3, 3}) == Approx(c6).epsilon(1e-10));
  CHECK(cells.at({3, 3, 2}) == Approx(edge_xy - c6).epsilon(1e-10));
  CHECK(cells.at({3, 2, 3}) == Approx(c7).epsilon(1e-10));
  CHECK(cells.at({2, 3, 3}) == Approx(c5).epsilon(1e-10));
  CHECK(cells.at({2, 2, 3}) == Approx(c4).epsilon(1e-10));
}

TEST_CASE("exact cells match the oracle for cells smaller than the particle and across walls", "[void_fraction][exact]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = 1.0;
  int with_walls = 0, tested = 0;
  for (int n = 0; n < 50; ++n) {
    // Cell edges from 0.3 r (many cells per particle) to 3 r, independently per axis.
    const Vec3 h(0.3 + 2.7 * u(rng), 0.3 + 2.7 * u(rng), 0.3 + 2.7 * u(rng));
    const cfddem::core::Index3 cells{1 + int(u(rng) * 6), 1 + int(u(rng) * 6), 1 + int(u(rng) * 6)};
    const Vec3 hi(h[0] * cells[0], h[1] * cells[1], h[2] * cells[2]);
    const StructuredGrid g(Box{Vec3::Zero(), hi}, cells);
    // Centres anywhere from 0.9 r outside the box to inside.
    const Vec3 c(-0.9 * r + u(rng) * (hi[0] + 1.8 * r), -0.9 * r + u(rng) * (hi[1] + 1.8 * r),
                 -0.9 * r + u(rng) * (hi[2] + 1.8 * r));
    const Vec3 nearest = c.cwiseMax(Vec3::Zero()).cwiseMin(hi);
    if ((c - nearest).norm() >= r) continue;  // entirely outside: an input error, tested elsewhere
    ++tested;
    double outside = 0;
    const auto mapped = exact_cells(g, c, r, &outside);
    double oracle_inside = 0;
    for (int k = 0; k < cells[2]; ++k)
      for (int j = 0; j < cells[1]; ++j)
        for (int i = 0; i < cells[0]; ++i) {
          const double lo[3] = {i * h[0] - c[0], j * h[1] - c[1], k * h[2] - c[2]};
          const double up[3] = {lo[0] + h[0], lo[1] + h[1], lo[2] + h[2]};
          const double expected = oracle::ball_box_volume(r, lo, up);
          oracle_inside += expected;
          const auto it = mapped.find({i, j, k});
          CHECK((it == mapped.end() ? 0.0 : it->second) == Approx(expected).margin(1e-10));
        }
    if (oracle_inside < 4.0 / 3.0 * kPi * r * r * r - 1e-6) ++with_walls;
    CHECK(outside == Approx(4.0 / 3.0 * kPi * r * r * r - oracle_inside).margin(1e-10));
  }
  CHECK(tested > 30);
  CHECK(with_walls > 10);
}
