// A small bed of the reference particles (1,500 spheres of 1.545 mm, 1150 kg/m3, settled about
// 35 mm high in a 24 x 6 mm column on 3 mm cells) through the whole coupled solver, one case per
// drag law and per coupling scheme, so that a failure names the model:
// - packed, at 0.2 m/s: the pressure gradient inside the bed (between cell layers 2 and 8, away
//   from the floor and the bed's surface) equals the drag law's own closed form for a uniform bed,
//   layer by layer, at the layers' void fraction:
//   -dp/dz = (1 - eps) per_solid(eps, U/eps) U / eps^2 + rho_g g (model A at steady state, no
//   slip of the particles; for Gidaspow's dense branch this is Ergun's equation);
// - fluidised, at 1.2 m/s: the time-averaged drop carries the bed's weight less buoyancy, within
//   5 % (measured 3 % short with both schemes: the floor holds part of the bed at times);
// - the momentum the gas takes from the particles is what they received (explicit coupling: to
//   round-off; semi-implicit: within 3 %, the scheme's linearisation);
// - the gas conserves mass at every step: inlet - outlet = the gas stored, sum rho V d(eps)/dt,
//   to 1e-12 of the inlet flow. psi_m (seed Eq. 15, |inlet - outlet| / inlet) counts the storage
//   as an error: it stays below 1e-6 in the packed bed, but in the bubbling bed the particles'
//   caps beyond the walls (the exact method counts only the volume inside the box) come and go
//   and store or release 1e-5 of the inlet flow, so psi_m reaches that much there (measured
//   5e-6 to 1.7e-5, at SIMPLE tolerances 1e-4 to 1e-6 alike).
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "solver/coupling/coupled_solver.hpp"
#include "solver/dem/settle_bed.hpp"

using namespace cfddem;
using core::Real;
using core::Vec3;

namespace {

constexpr Real kWidth = 0.024, kDepth = 0.006, kHeight = 0.12;
constexpr int kCells[3] = {8, 2, 40};
constexpr Real kGravity = 9.81;

// The poured bed settled without gas, once for all cases.
const dem::Particles& settled_bed() {
  static const dem::Particles bed = [] {
    omp_set_num_threads(1);
    dem::SettleSpec spec;
    spec.pour.count = 1500;
    spec.pour.box_hi = Vec3(kWidth, kDepth, kHeight);
    spec.pour.fill_height = 0.1;
    spec.pour.seed = 3;
    spec.duration = 0.3;
    spec.report_interval = 1.0;
    return dem::settle_bed(spec, [](const dem::Engine&, const dem::BedStatistics&) {}).particles();
  }();
  return bed;
}

struct BedRun {
  coupling::GasSetup gas;
  coupling::CouplingSettings settings;
};

BedRun bed_run(Real inlet_velocity, const drag::DragLaw& law, coupling::DragCoupling scheme) {
  const grid::StructuredGrid grid({{0, 0, 0}, {kWidth, kDepth, kHeight}}, {kCells[0], kCells[1], kCells[2]});
  BedRun r{{grid, gas::GasProperties{}, gas::BoundarySet::fluidised_bed(inlet_velocity, false), gas::SimpleSettings{},
            gas::ConvectionScheme{}},
           {}};
  r.settings.drag_law = law;
  r.settings.drag_coupling = scheme;
  return r;
}

coupling::CoupledSolver make_solver(const BedRun& r, bool frictionless_walls = false) {
  dem::DemSettings dem;
  if (frictionless_walls) dem.walls.friction.fill(0.0);
  dem.walls.lo = Vec3::Zero();
  dem.walls.hi = Vec3(kWidth, kDepth, kHeight);
  dem.time_step = r.settings.fluid_time_step / r.settings.dem_substeps;
  return coupling::CoupledSolver(dem::Engine(settled_bed(), dem), r.gas, r.settings, 1);
}

// Mean of a cell field over the horizontal layer k.
Real layer_mean(const grid::StructuredGrid& g, const std::vector<Real>& field, int k) {
  Real sum = 0;
  for (int j = 0; j < g.cells(1); ++j)
    for (int i = 0; i < g.cells(0); ++i) sum += field[g.linear({i, j, k})];
  return sum / (g.cells(0) * g.cells(1));
}

// The closed-form -dp/dz of a uniform bed at eps (header), Pa/m.
template <class Law>
Real uniform_bed_gradient(const Law& law, Real eps, Real superficial, const gas::GasProperties& gas) {
  const Real slip = superficial / eps;
  const Real per_solid = law.per_solid({eps, slip, 1.545e-3, gas.density, gas.viscosity});
  return (1 - eps) * per_solid * superficial / (eps * eps) + gas.density * kGravity;
}

struct Packed {
  Real measured, expected, worst_psi_m, worst_balance;
};

// |inlet - outlet - storage| / inlet of a step.
Real mass_balance_error(const gas::MassFlow& m) { return std::abs(m.inlet - m.outlet - m.storage_rate) / m.inlet; }

Packed packed_bed(const drag::DragLaw& law, coupling::DragCoupling scheme) {
  constexpr Real kU = 0.2;
  const BedRun r = bed_run(kU, law, scheme);
  coupling::CoupledSolver solver = make_solver(r);
  Real worst_psi_m = 0, worst_balance = 0;
  for (int step = 0; step < 300; ++step) {  // 30 ms
    const gas::StepReport report = solver.step().gas;
    worst_psi_m = std::max(worst_psi_m, report.psi_m);
    worst_balance = std::max(worst_balance, mass_balance_error(report.mass_flow));
  }
  const grid::StructuredGrid& g = solver.gas().grid();
  const auto& f = solver.gas().fields();
  constexpr int kLow = 2, kHigh = 8;
  const Real dz = g.spacing()[2];
  // Between the centres of the two layers, the trapezoid rule over the layers' gradients.
  Real expected = 0;
  std::visit(
      [&](const auto& typed) {
        for (int k = kLow; k < kHigh; ++k)
          expected += 0.5 * dz *
                      (uniform_bed_gradient(typed, layer_mean(g, f.void_fraction, k), kU, r.gas.properties) +
                       uniform_bed_gradient(typed, layer_mean(g, f.void_fraction, k + 1), kU, r.gas.properties));
      },
      law);
  return {layer_mean(g, f.pressure, kLow) - layer_mean(g, f.pressure, kHigh), expected, worst_psi_m, worst_balance};
}

struct Fluidised {
  Real mean_drop, weight_per_area, worst_psi_m, worst_balance, worst_interphase;
};

Real vertical_momentum(const dem::Particles& p) {
  Real sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) sum += p.mass[i] * p.velocity[i][2];
  return sum;
}

// Time-averaged drop from the floor (extrapolated from layers 0 and 1) to the top layer, less the
// gas's own hydrostatic head, over 0.1-0.3 s at 1.2 m/s, with frictionless side walls so that only
// the gas and the floor hold the bed up. Over the window the particles' mean gas force is their
// weight plus the change of their momentum over the window's length; that is the expectation.
Fluidised fluidised_bed(const drag::DragLaw& law, coupling::DragCoupling scheme) {
  const BedRun r = bed_run(1.2, law, scheme);
  coupling::CoupledSolver solver = make_solver(r, true);
  const grid::StructuredGrid& g = solver.gas().grid();
  const int top = g.cells(2) - 1;
  const Real head = r.gas.properties.density * kGravity * g.cell_centre({0, 0, top})[2];
  Real worst_psi_m = 0, worst_balance = 0, worst_interphase = 0, drop = 0;
  int samples = 0;
  Real momentum_start = 0;
  for (int step = 1; step <= 3000; ++step) {
    const coupling::CoupledStepReport coupled = solver.step();
    const gas::StepReport& report = coupled.gas;
    worst_interphase = std::max(worst_interphase, coupled.interphase_imbalance());
    worst_psi_m = std::max(worst_psi_m, report.psi_m);
    worst_balance = std::max(worst_balance, mass_balance_error(report.mass_flow));
    if (step == 1000) momentum_start = vertical_momentum(solver.dem().particles());
    if (step <= 1000) continue;
    const auto& pressure = solver.gas().fields().pressure;
    const Real p0 = layer_mean(g, pressure, 0), p1 = layer_mean(g, pressure, 1);
    drop += p0 + 0.5 * (p0 - p1) - layer_mean(g, pressure, top) - head;
    ++samples;
  }
  const dem::Particles& p = solver.dem().particles();
  Real weight = 0;
  for (std::size_t i = 0; i < p.size(); ++i) weight += p.mass[i] * kGravity * (1 - r.gas.properties.density / 1150.0);
  const Real window = 2000 * r.settings.fluid_time_step;
  const Real momentum_rate = (vertical_momentum(p) - momentum_start) / window;
  return {drop / samples, (weight + momentum_rate) / (kWidth * kDepth), worst_psi_m, worst_balance, worst_interphase};
}

}  // namespace

TEST_CASE("fluidised bed: the time-averaged pressure drop carries the bed's weight", "[coupling][verification]") {
  for (const auto scheme : {coupling::DragCoupling::semi_implicit, coupling::DragCoupling::explicit_drag}) {
    const Fluidised f = fluidised_bed(drag::Gidaspow{}, scheme);
    INFO((scheme == coupling::DragCoupling::semi_implicit ? "semi-implicit" : "explicit")
         << ": mean drop " << f.mean_drop << " Pa, weight and momentum change per area " << f.weight_per_area
         << " Pa, psi_m max " << f.worst_psi_m << ", mass balance error max " << f.worst_balance
         << ", interphase imbalance max " << f.worst_interphase);
    CHECK(f.mean_drop == Approx(f.weight_per_area).epsilon(0.05));
    CHECK(f.worst_balance < 1e-12);
    // Explicit coupling hands the gas the particles' own drag; the semi-implicit source differs by
    // its linearisation (coupled_solver.hpp), about 1 % here.
    if (scheme == coupling::DragCoupling::explicit_drag) CHECK(f.worst_interphase < 1e-12);
    else CHECK(f.worst_interphase < 0.03);
  }
}

TEST_CASE("packed bed below U_mf: the pressure drop is the drag law's closed form, layer by layer", "[coupling][verification]") {
  for (const drag::DragLaw& law : {drag::DragLaw{drag::Gidaspow{}}, drag::DragLaw{drag::Ergun{}}, drag::DragLaw{drag::WenYu{}},
                                   drag::DragLaw{drag::DiFelice{}}, drag::DragLaw{drag::Beetstra{}}}) {
    for (const auto scheme : {coupling::DragCoupling::semi_implicit, coupling::DragCoupling::explicit_drag}) {
      const Packed p = packed_bed(law, scheme);
      INFO(drag::name_of(law) << (scheme == coupling::DragCoupling::semi_implicit ? ", semi-implicit" : ", explicit")
                              << ": measured " << p.measured << " Pa, closed form " << p.expected << " Pa, psi_m max "
                              << p.worst_psi_m << ", mass balance error max " << p.worst_balance);
      CHECK(p.measured == Approx(p.expected).epsilon(0.02));
      CHECK(p.worst_psi_m < 1e-6);
      CHECK(p.worst_balance < 1e-12);
    }
  }
}
