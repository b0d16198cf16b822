#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/core/input_error.hpp"
#include "solver/void_fraction/particle_mapper.hpp"
#include "solver/void_fraction/random_packing.hpp"
#include "solver/void_fraction/void_fraction_field.hpp"

using namespace cfddem::void_fraction;
using cfddem::grid::Box;
using cfddem::grid::StructuredGrid;

namespace {

const Box kBox{{0, 0, 0}, {0.02, 0.008, 0.03}};
const double kR = 0.7725e-3;

std::vector<Method> all_methods() { return {Pcm{}, ExactOverlap{}, Satellite{}, KernelSmoothing{}}; }

// Random centres, a third of them snapped onto faces, edges or corners, some across walls.
std::vector<Vec3> awkward_centres(const StructuredGrid& g, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> centres;
  for (int p = 0; p < n; ++p) {
    Vec3 c;
    for (int a = 0; a < 3; ++a) {
      const double lo = g.box().lo[a] - 0.9 * kR, hi = g.box().hi[a] + 0.9 * kR;
      c[a] = lo + u(rng) * (hi - lo);
      if (u(rng) < 0.35) c[a] = g.face_position(a, std::min(int(u(rng) * (g.cells(a) + 1)), g.cells(a)));
    }
    const Vec3 nearest = c.cwiseMax(g.box().lo).cwiseMin(g.box().hi);
    if ((c - nearest).norm() >= 0.99 * kR) {  // beyond a corner: no volume inside, an input error
      --p;
      continue;
    }
    centres.push_back(c);
  }
  return centres;
}

}  // namespace

TEST_CASE("every method conserves each particle's volume, faces, edges, corners and walls included",
          "[void_fraction]") {
  for (const cfddem::core::Index3 cells : {cfddem::core::Index3{20, 8, 30}, {9, 2, 12}, {4, 1, 5}}) {
    const StructuredGrid g(kBox, cells);
    const auto centres = awkward_centres(g, 300, 17);
    const std::vector<Real> radii(centres.size(), kR);
    ParticleMapper mapper(2);
    for (const auto& method : all_methods()) {
      CellWeights w;
      mapper.map(method, g, {centres, radii}, w);
      INFO(method_name(method) << " on " << cells[0] << "x" << cells[1] << "x" << cells[2]);
      REQUIRE(w.particle_count() == centres.size());
      for (std::size_t p = 0; p < centres.size(); ++p) {
        double sum = w.outside_volumes[p];
        for (std::size_t e = w.begin(p); e < w.end(p); ++e) {
          CHECK(w.volumes[e] > 0);
          sum += w.volumes[e];
        }
        CHECK(std::abs(sum - w.particle_volumes[p]) <= 1e-12 * w.particle_volumes[p]);
      }
    }
  }
}

TEST_CASE("parallel mapping gives the same entries as one thread", "[void_fraction]") {
  const StructuredGrid g(kBox, {13, 3, 19});
  const auto centres = awkward_centres(g, 501, 23);
  const std::vector<Real> radii(centres.size(), kR);
  ParticleMapper one(1), two(2);
  CellWeights a, b;
  one.map(ExactOverlap{}, g, {centres, radii}, a);
  two.map(ExactOverlap{}, g, {centres, radii}, b);
  CHECK(a.offsets == b.offsets);
  CHECK(a.cells == b.cells);
  CHECK(a.volumes == b.volumes);
}

TEST_CASE("PCM, satellite and kernel approach the exact field as cells grow", "[void_fraction]") {
  PackingSpec spec;
  spec.region = Box{{0, 0, 0}, {0.03, 0.008, 0.03}};
  spec.radius = kR;
  spec.count = 1850;  // solid fraction about 0.50
  const Packing bed = random_packing(spec);
  REQUIRE(bed.converged);
  const std::vector<Real> radii(bed.centres.size(), kR);
  ParticleMapper mapper(2);
  std::vector<double> previous(4, 1e9);
  for (double cell_over_dp : {1.3, 2.6, 5.2}) {
    const double h = cell_over_dp * 2 * kR;
    const cfddem::core::Index3 cells{int(std::lround(0.03 / h)), 1, int(std::lround(0.03 / h))};
    const StructuredGrid g(spec.region, cells);
    CellWeights w;
    VoidFractionField exact, other;
    mapper.map(ExactOverlap{}, g, {bed.centres, radii}, w);
    assemble_void_fraction(g, w, {}, exact);
    const auto methods = all_methods();
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (m == 1) continue;
      mapper.map(methods[m], g, {bed.centres, radii}, w);
      assemble_void_fraction(g, w, {}, other);
      double error = 0;
      for (std::size_t c = 0; c < g.cell_count(); ++c) error += std::abs(other.eps[c] - exact.eps[c]);
      error /= static_cast<double>(g.cell_count());
      INFO(method_name(methods[m]) << " at S_c/d_p ~ " << cell_over_dp << ": mean |eps error| " << error);
      CHECK(error < previous[m]);
      CHECK(error > 0);
      previous[m] = error;
    }
  }
}

TEST_CASE("the satellite layout: 29 points in the unit ball, centred, isotropic", "[void_fraction]") {
  const auto& points = Satellite::layout();
  Vec3 mean = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    CHECK(p.norm() < 1.0);
    mean += p / 29.0;
    second += p * p.transpose() / 29.0;
  }
  CHECK(mean.norm() < 1e-15);
  CHECK(second(0, 0) == Approx(second(1, 1)).epsilon(1e-14));
  CHECK(second(0, 0) == Approx(second(2, 2)).epsilon(1e-14));
  CHECK(std::abs(second(0, 1)) < 1e-15);
}

TEST_CASE("a lower eps clamp counts the volume it removes", "[void_fraction]") {
  // 40 particles centred in one 4 mm cell: PCM puts 40 V_p there, eps far below 0.35.
  const StructuredGrid g(Box{{0, 0, 0}, {0.012, 0.004, 0.012}}, {3, 1, 3});
  std::vector<Vec3> centres(40, Vec3(0.006, 0.002, 0.006));
  const std::vector<Real> radii(centres.size(), kR);
  ParticleMapper mapper(1);
  CellWeights w;
  mapper.map(Pcm{}, g, {centres, radii}, w);
  VoidFractionField free, clamped;
  assemble_void_fraction(g, w, {}, free);
  assemble_void_fraction(g, w, EpsClamp::at(0.35), clamped);
  const double solid = 40 * w.particle_volumes[0], dv = g.cell_volume();
  CHECK(free.eps[4] == Approx(1 - solid / dv));
  CHECK(free.min_eps_unclamped == Approx(1 - solid / dv));
  CHECK(free.removed_by_clamp == 0);
  CHECK(clamped.eps[4] == 0.35);
  CHECK(clamped.clamped_cells == 1);
  CHECK(clamped.removed_by_clamp == Approx(solid - 0.65 * dv).epsilon(1e-13));
  CHECK(clamped.solid_volume[4] == Approx(solid));  // the map itself is not altered
  CHECK_THROWS_AS(EpsClamp::at(1.0), cfddem::core::InputError);
  CHECK_THROWS_AS(EpsClamp::at(-0.1), cfddem::core::InputError);
}

TEST_CASE("bad particles name the particle index and the field", "[void_fraction]") {
  const StructuredGrid g(kBox, {4, 1, 6});
  std::vector<Vec3> centres(3, Vec3(0.01, 0.004, 0.01));
  std::vector<Real> radii(3, kR);
  ParticleMapper mapper(1);
  CellWeights w;
  auto field_of = [&]() -> std::string {
    try {
      mapper.map(ExactOverlap{}, g, {centres, radii}, w);
    } catch (const cfddem::core::InputError& e) {
      return e.field();
    }
    return "";
  };
  CHECK(field_of().empty());
  radii[1] = 0;
  CHECK(field_of() == "particles[1].radius");
  radii[1] = -kR;
  CHECK(field_of() == "particles[1].radius");
  radii[1] = std::nan("");
  CHECK(field_of() == "particles[1].radius");
  radii[1] = kR;
  centres[2][1] = std::numeric_limits<double>::infinity();
  CHECK(field_of() == "particles[2].centre");
  centres[2] = Vec3(0.01, 0.004 + 0.004 + kR, 0.01);  // touches the wall y = 8 mm from outside
  CHECK(field_of() == "particles[2]");
  centres[2] = Vec3(0.01, 0.004 + 0.004 + 0.99 * kR, 0.01);  // a sliver inside
  CHECK(field_of().empty());
  radii.pop_back();
  CHECK(field_of() == "particles.radii");
  CHECK_THROWS_AS(KernelSmoothing(0.0), cfddem::core::InputError);
  CHECK_THROWS_AS(method_from_name("gaussian"), cfddem::core::InputError);
}

TEST_CASE("PCM and satellite cells agree with brute-force point location on the grid", "[void_fraction]") {
  for (const cfddem::core::Index3 cells : {cfddem::core::Index3{20, 8, 30}, {9, 2, 12}, {4, 1, 5}}) {
    const StructuredGrid g(kBox, cells);
    const auto centres = awkward_centres(g, 300, 29);
    const std::vector<Real> radii(centres.size(), kR);
    ParticleMapper mapper(1);
    CellWeights pcm, sat;
    mapper.map(Pcm{}, g, {centres, radii}, pcm);
    mapper.map(Satellite{}, g, {centres, radii}, sat);
    for (std::size_t p = 0; p < centres.size(); ++p) {
      const cfddem::core::Index3 holding{g.axis_cell(0, centres[p][0]), g.axis_cell(1, centres[p][1]),
                                         g.axis_cell(2, centres[p][2])};
      CHECK(pcm.cells[pcm.begin(p)] == g.linear(holding));
      std::vector<double> expected(g.cell_count(), 0.0), got(g.cell_count(), 0.0);
      double outside = 0;
      for (const auto& offset : Satellite::layout()) {
        const auto cell = g.locate(centres[p] + kR * offset);
        (cell ? expected[g.linear(*cell)] : outside) += sat.particle_volumes[p] / 29;
      }
      for (std::size_t e = sat.begin(p); e < sat.end(p); ++e) got[sat.cells[e]] += sat.volumes[e];
      for (std::size_t c = 0; c < g.cell_count(); ++c) REQUIRE(got[c] == Approx(expected[c]).margin(1e-24));
      CHECK(sat.outside_volumes[p] == Approx(outside).margin(1e-24));
    }
  }
}
