// Field averages against sums done by hand: two samples of a 2 x 1 x 1 grid, particles of known
// volume and velocity, and the state written and read back unchanged.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/probes/field_average.hpp"

using namespace cfddem;
using namespace cfddem::probes;
using core::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;
double sphere(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
}  // namespace

TEST_CASE("field averages are the means and variances of the samples, cell by cell", "[probes][field_average]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.02, 0.01, 0.01}}, {2, 1, 1});  // cells of 1e-6 m3
  FieldAverage average(grid);
  const std::vector<double> eps1{0.4, 1.0}, eps2{0.6, 1.0}, p1{100, 0}, p2{300, 0};
  const std::vector<Vec3> u1{{1, 0, 2}, {0, 0, 0}}, u2{{3, 0, 2}, {0, 0, 0}};
  // Sample 1: particle a (r 1 mm) in cell 0 moving +x at 1 m/s; b (r 2 mm) in cell 0 at rest.
  // Sample 2: a at -x 1 m/s; b has left the grid (not binned).
  const std::vector<double> radius{1e-3, 2e-3};
  const std::vector<Vec3> x1{{0.005, 0.005, 0.005}, {0.006, 0.005, 0.005}}, x2{{0.005, 0.005, 0.005}, {0.05, 0.005, 0.005}};
  const std::vector<Vec3> v1{{1, 0, 0}, {0, 0, 0}}, v2{{-1, 0, 0}, {0, 0, 0}};
  average.add({eps1, p1, u1}, {x1, v1, radius});
  average.add({eps2, p2, u2}, {x2, v2, radius});
  const auto a = average.result();
  CHECK(a.samples == 2);
  CHECK(a.void_fraction_mean[0] == Approx(0.5));
  CHECK(a.void_fraction_variance[0] == Approx(0.01));  // ((0.4-0.5)^2 + (0.6-0.5)^2) / 2
  CHECK(a.void_fraction_variance[1] == 0.0);
  CHECK(a.pressure_mean[0] == Approx(200));
  CHECK(a.pressure_variance[0] == Approx(10000));
  CHECK(a.gas_velocity_mean[0].isApprox(Vec3(2, 0, 2)));
  CHECK(a.gas_velocity_variance[0][0] == Approx(1.0));
  CHECK(a.gas_velocity_variance[0][2] == Approx(0.0).margin(1e-12));
  // Solids: V_a twice and V_b once in cell 0 over two samples of a 1e-6 m3 cell.
  const double va = sphere(1e-3), vb = sphere(2e-3);
  CHECK(a.solids_volume_fraction[0] == Approx((2 * va + vb) / (2 * 1e-6)));
  // Volume-weighted velocity: (va*1 + vb*0 + va*(-1)) / (2 va + vb) = 0; variance (2 va) / (2 va + vb).
  CHECK(a.particle_velocity_mean[0][0] == Approx(0.0).margin(1e-12));
  CHECK(a.particle_velocity_variance[0][0] == Approx(2 * va / (2 * va + vb)));
  CHECK(a.solids_flux_mean[0][0] == Approx(0.0).margin(1e-12));  // va (1 - 1) / (2 samples x 1e-6)
  // Cell 1 never held a particle: zeros there, told apart by its solids fraction.
  CHECK(a.solids_volume_fraction[1] == 0.0);
  CHECK(a.particle_velocity_mean[1] == Vec3::Zero());
}

TEST_CASE("a field average's state reads back unchanged and refuses another grid", "[probes][field_average]") {
  const grid::StructuredGrid grid({{0, 0, 0}, {0.02, 0.01, 0.01}}, {2, 1, 1});
  FieldAverage average(grid);
  const std::vector<double> eps{0.45, 0.9}, p{12, 3}, r{1e-3};
  const std::vector<Vec3> u{{0.1, 0.2, 0.3}, {1, 2, 3}}, x{{0.015, 0.005, 0.005}}, v{{0.5, -0.5, 2}};
  average.add({eps, p, u}, {x, v, r});
  core::StateWriter out;
  average.save_state(out);
  core::StateReader in(out.sealed(), "test");
  FieldAverage again(grid);
  again.load_state(in);
  CHECK(in.at_end());
  const auto a = average.result(), b = again.result();
  CHECK(b.samples == 1);
  CHECK(b.void_fraction_mean == a.void_fraction_mean);
  CHECK(b.particle_velocity_mean == a.particle_velocity_mean);
  CHECK(b.solids_flux_mean == a.solids_flux_mean);
  const grid::StructuredGrid other({{0, 0, 0}, {0.03, 0.01, 0.01}}, {3, 1, 1});
  FieldAverage wrong(other);
  core::StateReader in2(out.sealed(), "test");
  CHECK_THROWS(wrong.load_state(in2));
}
