// solver/README.md section 8: one particle settling in still gas reaches the
// terminal velocity the drag law gives in closed form (weight less buoyancy = drag).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "solver/coupling/coupled_solver.hpp"

using namespace cfddem;
using core::Real;
using core::Vec3;

namespace {

Real bisect(const std::function<Real(Real)>& f, Real lo, Real hi) {
  for (int i = 0; i < 200; ++i) {
    const Real mid = 0.5 * (lo + hi);
    (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("a settling particle reaches the drag law's terminal velocity within 1 %", "[coupling][verification]") {
  // 50 um polystyrene sphere in the reference gas: Re about 0.25, relaxation time about 8 ms.
  const Real d = 50e-6, rho_p = 1150.0;
  const grid::Box box{{0, 0, 0}, {0.004, 0.004, 0.016}};
  const grid::StructuredGrid grid(box, {4, 4, 16});
  const gas::GasProperties air;
  const coupling::GasSetup gas{grid, air, gas::BoundarySet::closed_box(), gas::SimpleSettings{}, gas::ConvectionScheme{}};

  dem::DemSettings dem_settings;
  dem_settings.normal_stiffness = 1e-2;  // no contact ever happens; soft enough for dt = 5 us
  dem_settings.walls.lo = box.lo;
  dem_settings.walls.hi = box.hi;
  dem::Particles particles;
  particles.add({0.002, 0.002, 0.014}, Vec3::Zero(), d / 2, rho_p);
  coupling::CouplingSettings settings;
  settings.drag_law = drag::WenYu{};
  coupling::CoupledSolver solver(dem::Engine(std::move(particles), dem_settings), gas, settings);

  for (int step = 0; step < 600; ++step) solver.step();  // 60 ms, about 7 relaxation times

  const auto& p = solver.dem().particles();
  coupling::GasAtCells cells;
  coupling::gas_at_cells(solver.gas(), cells);
  coupling::ParticleGasState at;
  coupling::sample_gas(settings, air, grid, cells, solver.gas().fields().void_fraction, p, at);
  const Real slip = (p.velocity[0] - at.gas_velocity[0]).norm();
  REQUIRE(p.velocity[0][2] < 0);

  // Closed form: (rho_p - rho_g) g V = V per_solid(eps, s) s at the particle's eps.
  const auto excess = [&](Real s) {
    return drag::WenYu{}.per_solid({at.void_fraction[0], s, d, air.density, air.viscosity}) * s -
           (rho_p - air.density) * 9.81;
  };
  const Real terminal = bisect(excess, 1e-6, 10.0);
  CHECK(terminal == Approx(0.08).epsilon(0.1));  // Stokes 0.087 m/s less the Schiller-Naumann correction
  CHECK(slip == Approx(terminal).epsilon(0.01));
}
