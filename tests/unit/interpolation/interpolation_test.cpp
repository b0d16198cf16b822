#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

#include "solver/interpolation/deposition.hpp"
#include "solver/interpolation/point_interpolation.hpp"
#include "solver/void_fraction/particle_mapper.hpp"
#include "solver/void_fraction/void_fraction_field.hpp"

using namespace cfddem::interpolation;
using cfddem::grid::Box;
using cfddem::grid::StructuredGrid;

namespace {

template <class F>
std::vector<decltype(std::declval<F>()(Vec3()))> sample_at_centres(const StructuredGrid& g, F f) {
  std::vector<decltype(f(Vec3()))> field(g.cell_count());
  for (std::size_t c = 0; c < g.cell_count(); ++c) field[c] = f(g.cell_centre(g.ijk(c)));
  return field;
}

std::vector<Vec3> random_points(const Box& box, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i)
    points.push_back(box.lo + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(box.extent()));
  return points;
}

const Box kBox{{0.0, 0.0, 0.0}, {0.09, 0.008, 0.05}};

}  // namespace

TEST_CASE("both schemes reproduce linear fields exactly, walls and single-cell axes included", "[interpolation]") {
  const auto linear = [](const Vec3& x) { return 2.0 + 30.0 * x[0] - 70.0 * x[1] + 11.0 * x[2]; };
  const auto vector_field = [](const Vec3& x) { return Vec3(1 + 5 * x[0], -3 * x[2], 2 * x[0] + 7 * x[1]); };
  for (const cfddem::core::Index3 cells : {cfddem::core::Index3{9, 4, 5}, {36, 2, 20}, {2, 3, 2}}) {
    const StructuredGrid g(kBox, cells);
    const auto scalar = sample_at_centres(g, linear);
    const auto vec = sample_at_centres(g, vector_field);
    const auto points = random_points(kBox, 300, 3);
    for (const Scheme& scheme : {Scheme{CellGradient{}}, Scheme{Trilinear{}}}) {
      std::vector<Real> got;
      std::vector<Vec3> got_vec;
      interpolate(scheme, g, scalar, points, got);
      interpolate(scheme, g, vec, points, got_vec);
      for (std::size_t p = 0; p < points.size(); ++p) {
        CHECK(got[p] == Approx(linear(points[p])).epsilon(1e-12));
        CHECK((got_vec[p] - vector_field(points[p])).norm() < 1e-12);
      }
    }
  }
  // One cell across y: a field constant in y is still reproduced exactly.
  const StructuredGrid pseudo2d(kBox, {18, 1, 10});
  const auto xz = [](const Vec3& x) { return 1.0 - 4.0 * x[0] + 9.0 * x[2]; };
  const auto field = sample_at_centres(pseudo2d, xz);
  const auto points = random_points(kBox, 100, 5);
  for (const Scheme& scheme : {Scheme{CellGradient{}}, Scheme{Trilinear{}}}) {
    std::vector<Real> got;
    interpolate(scheme, pseudo2d, field, points, got);
    for (std::size_t p = 0; p < points.size(); ++p) CHECK(got[p] == Approx(xz(points[p])).epsilon(1e-12));
  }
}

TEST_CASE("the Green-Gauss gradient of Eq. 12 is exact for a linear field", "[interpolation]") {
  const StructuredGrid g(kBox, {7, 3, 6});
  const auto field = sample_at_centres(g, [](const Vec3& x) { return 3.0 * x[0] - 2.0 * x[1] + 0.5 * x[2]; });
  const double expected[3] = {3.0, -2.0, 0.5};
  for (std::size_t c = 0; c < g.cell_count(); ++c)
    for (int a = 0; a < 3; ++a) CHECK(green_gauss_derivative(g, field, g.ijk(c), a) == Approx(expected[a]).epsilon(1e-11));
}

TEST_CASE("both schemes converge at second order on a smooth field", "[interpolation]") {
  const auto smooth = [](const Vec3& x) { return std::sin(40.0 * x[0]) * std::cos(200.0 * x[1]) * std::exp(20.0 * x[2]); };
  const auto points = random_points(kBox, 2000, 9);
  for (const Scheme& scheme : {Scheme{CellGradient{}}, Scheme{Trilinear{}}}) {
    std::vector<double> errors;
    for (int refine : {1, 2, 4, 8}) {
      const StructuredGrid g(kBox, {9 * refine, 2 * refine, 5 * refine});
      const auto field = sample_at_centres(g, smooth);
      std::vector<Real> got;
      interpolate(scheme, g, field, points, got);
      double worst = 0;
      for (std::size_t p = 0; p < points.size(); ++p) worst = std::max(worst, std::abs(got[p] - smooth(points[p])));
      errors.push_back(worst);
    }
    for (std::size_t i = 1; i < errors.size(); ++i) {
      const double order = std::log2(errors[i - 1] / errors[i]);
      INFO((std::holds_alternative<CellGradient>(scheme) ? "Eq. 12" : "trilinear") << " refinement " << i << ": max error "
                                                                                   << errors[i] << ", order " << order);
      CHECK(order > 1.8);
      CHECK(order < 2.3);
    }
  }
}

TEST_CASE("deposition uses the void-fraction weights and conserves the deposited total", "[interpolation]") {
  namespace vf = cfddem::void_fraction;
  const StructuredGrid g(kBox, {30, 3, 17});
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-0.0006, 1.0);
  std::vector<Vec3> centres;
  std::vector<Vec3> momentum;
  std::vector<Real> volume_as_quantity;
  for (int p = 0; p < 400; ++p) {  // some centres beyond the walls: parts outside the domain
    centres.push_back(Vec3(u(rng) * 0.09, u(rng) * 0.008, u(rng) * 0.05));
    momentum.push_back(Vec3(u(rng), -u(rng), 2 * u(rng)));
  }
  const std::vector<Real> radii(centres.size(), 0.7725e-3);
  vf::CellWeights w;
  vf::ParticleMapper mapper(2);
  mapper.map(vf::ExactOverlap{}, g, {centres, radii}, w);
  double outside = 0;
  for (double o : w.outside_volumes) outside += o;
  REQUIRE(outside > 0);

  std::vector<Vec3> cells(g.cell_count(), Vec3::Zero());
  deposit(w, momentum, Share::InsideShare, cells);
  Vec3 total_in = Vec3::Zero(), total_out = Vec3::Zero();
  for (const auto& m : momentum) total_in += m;
  for (const auto& c : cells) total_out += c;
  CHECK((total_out - total_in).norm() < 1e-12 * total_in.norm());

  // VolumeShare of V_p reproduces the void fraction's solid volume cell by cell.
  std::vector<Real> solid(g.cell_count(), 0.0);
  deposit(w, w.particle_volumes, Share::VolumeShare, solid);
  vf::VoidFractionField field;
  vf::assemble_void_fraction(g, w, {}, field);
  for (std::size_t c = 0; c < g.cell_count(); ++c) CHECK(solid[c] == Approx(field.solid_volume[c]).margin(1e-20));
}

TEST_CASE("cell-gradient interpolation at many points gives each point's own evaluation, byte for byte",
          "[interpolation]") {
  // More points than cells takes the path that computes each cell's derivatives once; it must
  // give what CellGradient::at gives point by point, for scalar and vector fields, walls and
  // single-cell axes included.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const cfddem::core::Index3 cells : {cfddem::core::Index3{6, 1, 9}, {5, 3, 7}, {1, 1, 4}}) {
    const StructuredGrid g(kBox, cells);
    std::vector<Real> scalar(g.cell_count());
    std::vector<Vec3> vector(g.cell_count());
    for (std::size_t c = 0; c < g.cell_count(); ++c) {
      scalar[c] = u(rng);
      vector[c] = Vec3(u(rng), u(rng), u(rng));
    }
    const std::vector<Vec3> points = random_points(kBox, static_cast<int>(4 * g.cell_count()), 5);
    std::vector<Real> scalar_out;
    std::vector<Vec3> vector_out;
    interpolate(Scheme{CellGradient{}}, g, scalar, points, scalar_out);
    interpolate(Scheme{CellGradient{}}, g, vector, points, vector_out);
    long differ = 0;
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Real s = CellGradient{}.at(g, scalar, points[p]);
      const Vec3 v = CellGradient{}.at(g, vector, points[p]);
      differ += std::memcmp(&s, &scalar_out[p], sizeof s) != 0;
      differ += std::memcmp(v.data(), vector_out[p].data(), sizeof(Real) * 3) != 0;
    }
    CHECK(differ == 0);
  }
}
