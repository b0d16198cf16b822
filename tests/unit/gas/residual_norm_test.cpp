// The normalised residuals of residual_norm.hpp, against closed forms: a plug flow in a column
// with slip walls is an exact steady solution (residuals at round-off); one face velocity raised
// by delta then gives a continuity residual of 2 delta / (U n_x n_y) and a z-momentum residual of
// 2 a_P delta / (U sum a_P), while the x and y components, zero everywhere, stay at round-off.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_solver.hpp"
#include "solver/gas/momentum_assembly.hpp"
#include "solver/gas/pressure_correction.hpp"
#include "solver/gas/residual_norm.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {
constexpr double kU = 0.9;
constexpr int kNx = 6, kNy = 5, kNz = 10;

const grid::StructuredGrid& column() {
  static const grid::StructuredGrid grid({{0, 0, 0}, {0.03, 0.02, 0.1}}, {kNx, kNy, kNz});
  return grid;
}

BoundarySet slip_column() {
  BoundarySet bc = BoundarySet::fluidised_bed(kU, true);
  bc.sides[gas::kLeft].kind = bc.sides[gas::kRight].kind = SideKind::slip_wall;
  return bc;
}

// The plug flow the solver starts from, with its mass fluxes.
GasFields plug_flow(const BoundarySet& bc) {
  const GasSolver solver(column(), GasProperties{}, bc, SimpleSettings{}, FirstOrderUpwind{});
  GasFields f = solver.fields();
  update_mass_fluxes(column(), GasProperties{}, f);
  return f;
}

std::size_t interior_z_face() { return FaceLayout(column().cells(), 2).linear({2, 3, 5}); }
}  // namespace

TEST_CASE("cell speeds are |u| at the centres, each component the mean of two faces", "[gas][residual]") {
  GasFields f = plug_flow(slip_column());
  const Index3& cells = column().cells();
  for (int a = 0; a < 3; ++a) {
    const FaceLayout layout(cells, a);
    for (int k = 0; k < layout.dims[2]; ++k)
      for (int j = 0; j < layout.dims[1]; ++j)
        for (int i = 0; i < layout.dims[0]; ++i) {
          const Index3 q{i, j, k};
          // u_x = x at the face, u_y = 2, u_z = -2: at a cell centre |u| = sqrt(x_c^2 + 8).
          f.velocity[a][layout.linear(q)] = a == 0 ? i * column().spacing(0) : (a == 1 ? 2.0 : -2.0);
        }
  }
  std::vector<Real> speed;
  cell_speeds(column(), f, speed);
  REQUIRE(speed.size() == column().cell_count());
  for (std::size_t n = 0; n < speed.size(); ++n) {
    const double x = column().cell_centre(column().ijk(n))[0];
    CHECK(speed[n] == Approx(std::sqrt(x * x + 8)).epsilon(1e-14));
  }
}

TEST_CASE("the continuity reference is the inlet's mass flow, or a closed box's largest section", "[gas][residual]") {
  const GasProperties gas;
  CHECK(reference_mass_flow(column(), gas, slip_column(), kU) == Approx(gas.density * kU * 0.03 * 0.02).epsilon(1e-14));
  CHECK(reference_mass_flow(column(), gas, BoundarySet::closed_box(), 0.5) ==
        Approx(gas.density * 0.5 * 0.03 * 0.1).epsilon(1e-14));
}

TEST_CASE("one disturbed face gives the closed-form normalised residuals", "[gas][residual]") {
  const BoundarySet bc = slip_column();
  const GasProperties gas;
  GasFields f = plug_flow(bc);
  const Real floor = kSpeedFloorFraction * kU;
  const InterphaseSource none;
  std::vector<Real> speed;
  const auto momentum = [&](int axis, StencilSystem& system) {
    cell_speeds(column(), f, speed);
    const MomentumProblem problem{column(), gas, bc, none, 0, 0.7, false, speed, floor};
    return assemble_momentum(problem, FirstOrderUpwind{}, axis, f, system);
  };
  const Real flow = reference_mass_flow(column(), gas, bc, kU);
  StencilSystem cells_system(column().cells());
  std::array<std::unique_ptr<StencilSystem>, 3> systems;
  for (int a = 0; a < 3; ++a) systems[a] = std::make_unique<StencilSystem>(FaceLayout(column().cells(), a).dims);

  SECTION("the plug flow is converged to round-off") {
    for (int a = 0; a < 3; ++a) CHECK(momentum(a, *systems[a]).value() < 1e-12);
    CHECK(assemble_pressure_correction(column(), gas, bc, 0, f, cells_system, flow).value() < 1e-13);
  }
  SECTION("u_z + delta on one interior face") {
    const Real delta = 1e-6 * kU;
    const std::size_t p = interior_z_face();
    f.velocity[2][p] += delta;
    const ScaledResidual z = momentum(2, *systems[2]);  // mass fluxes still those of the plug flow
    const Real a_p = systems[2]->diagonal[p] * 0.7;
    Real sum_a = 0;
    const FaceLayout layout(column().cells(), 2);
    for (std::size_t n = 0; n < layout.size; ++n)
      if (n >= layout.stride[2]) sum_a += systems[2]->diagonal[n] * 0.7;  // the inlet's nodes are fixed
    // A conservative upwind operator: a_P equals the sum of the coefficients that point at P.
    CHECK(z.absolute == Approx(2 * a_p * delta).epsilon(1e-4));
    CHECK(z.value() == Approx(2 * a_p * delta / (kU * sum_a)).epsilon(1e-4));
    for (int a = 0; a < 2; ++a) CHECK(momentum(a, *systems[a]).value() < 1e-12);
    update_mass_fluxes(column(), gas, f);
    const ScaledResidual c = assemble_pressure_correction(column(), gas, bc, 0, f, cells_system, flow);
    CHECK(c.value() == Approx(2 * delta / (kU * kNx * kNy)).epsilon(1e-6));
  }
}
