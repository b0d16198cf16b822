#include "solver/gas/gas_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "solver/core/input_error.hpp"
#include "solver/gas/cell_velocity.hpp"
#include "solver/gas/courant_exceeded.hpp"
#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_divergence.hpp"
#include "solver/gas/momentum_assembly.hpp"
#include "solver/gas/parallel_loop.hpp"
#include "solver/gas/pressure_correction.hpp"

namespace cfddem::gas {

namespace {
const char* const kVelocityField[3] = {"gas.velocity.x", "gas.velocity.y", "gas.velocity.z"};

Index3 face_dims(const Index3& cells, int axis) { return FaceLayout(cells, axis).dims; }

Index3 unravel(const Index3& dims, std::size_t n) {
  const auto nx = static_cast<std::size_t>(dims[0]), ny = static_cast<std::size_t>(dims[1]);
  return {static_cast<int>(n % nx), static_cast<int>((n / nx) % ny), static_cast<int>(n / (nx * ny))};
}
}  // namespace

GasSolver::GasSolver(const grid::StructuredGrid& grid, const GasProperties& gas, const BoundarySet& boundaries,
                     const SimpleSettings& settings, const ConvectionScheme& scheme)
    : grid_(grid),
      gas_(gas),
      boundaries_(boundaries),
      settings_(settings),
      scheme_(scheme),
      pressure_system_(grid.cells()),
      pressure_correction_(Vector::Zero(static_cast<Eigen::Index>(grid.cell_count()))),
      pressure_solver_(grid.cells(), settings.pressure_solver, settings.pressure_solver_tolerance,
                       settings.reuse_pressure_factorisation) {
  validate(gas_);
  validate(boundaries_);
  if (boundaries_.has_inlet() && boundaries_.bottom().window && !(inlet_area(grid_, boundaries_.bottom()) > 0))
    throw core::InputError("gas.boundary.z_lo.window", "outside the floor", "must overlap the floor of the grid's box");
  validate(settings_);
  const std::size_t cells = grid_.cell_count();
  fields_.void_fraction.assign(cells, 1.0);
  fields_.void_fraction_old.assign(cells, 1.0);
  fields_.pressure.assign(cells, 0.0);
  for (int a = 0; a < 3; ++a) {
    const Index3 dims = face_dims(grid_.cells(), a);
    const std::size_t faces = FaceLayout(grid_.cells(), a).size;
    fields_.velocity[a].assign(faces, 0.0);
    fields_.mass_flux[a].assign(faces, 0.0);
    fields_.pressure_coefficient[a].assign(faces, 0.0);
    momentum_[a] = std::make_unique<StencilSystem>(dims);
    momentum_solution_[a] = Vector::Zero(static_cast<Eigen::Index>(faces));
  }
  reset_to_plug_flow();
}

void GasSolver::reset_to_plug_flow() {
  const FaceLayout z(grid_.cells(), 2);
  for (auto& u : fields_.velocity) std::fill(u.begin(), u.end(), 0.0);
  if (boundaries_.has_inlet()) {
    // Plug flow of the inflow spread over the cross-section; the floor's faces take the inlet's own
    // values below (apply_fixed_velocities), and the first SIMPLE iterations spread a window's jet.
    // (Without a window the share is exactly 1.)
    const Side& inlet = boundaries_.side(2, 0);
    const Real superficial = inlet.superficial_velocity * (inlet_area(grid_, inlet) / floor_area(grid_));
    for (int k = 0; k <= grid_.cells(2); ++k)
      for (int j = 0; j < grid_.cells(1); ++j)
        for (int i = 0; i < grid_.cells(0); ++i) {
          const Real eps = fields_.void_fraction[grid_.linear(i, j, std::min(k, grid_.cells(2) - 1))];
          fields_.velocity[2][z.linear({i, j, k})] = superficial / eps;
        }
  }
  // Hydrostatic start: model A balances -eps grad p + eps rho g at rest, so p = rho g . x + const,
  // with the constant set by the outlet (or by the first cell of a closed box).
  const Vec3 origin = boundaries_.has_outlet() ? Vec3(0, 0, grid_.box().hi[2]) : grid_.cell_centre({0, 0, 0});
  const Vec3 gravity = boundaries_.has_outlet() ? Vec3(0, 0, gas_.gravity[2]) : gas_.gravity;
  const Real reference = boundaries_.has_outlet() ? boundaries_.side(2, 1).pressure : 0;
  for (std::size_t n = 0; n < grid_.cell_count(); ++n) {
    const Vec3 x = grid_.cell_centre(grid_.ijk(n));
    const Vec3 offset = boundaries_.has_outlet() ? Vec3(0, 0, x[2] - origin[2]) : Vec3(x - origin);
    fields_.pressure[n] = reference + gas_.density * gravity.dot(offset);
  }
  for (int a = 0; a < 3; ++a) {
    apply_fixed_velocities(grid_, boundaries_, a, fields_);
    fields_.velocity_old[a] = fields_.velocity[a];
  }
  update_mass_fluxes(grid_, gas_, fields_);
}

void GasSolver::validate_void_fraction(const std::vector<Real>& eps) const {
  if (eps.size() != grid_.cell_count())
    throw core::InputError("gas.void_fraction", fmt::format("{} values", eps.size()),
                           fmt::format("must give one value per cell ({})", grid_.cell_count()));
  for (std::size_t n = 0; n < eps.size(); ++n)
    if (!(eps[n] > 0 && eps[n] <= 1)) {
      const Index3 c = grid_.ijk(n);
      throw core::InputError("gas.void_fraction", fmt::format("{}", eps[n]),
                             fmt::format("must lie in (0, 1] (cell {}, {}, {})", c[0], c[1], c[2]));
    }
}

void GasSolver::initialise_void_fraction(const std::vector<Real>& eps) {
  validate_void_fraction(eps);
  fields_.void_fraction = eps;
  fields_.void_fraction_old = eps;
  reset_to_plug_flow();
}

void GasSolver::set_void_fraction(const std::vector<Real>& eps) {
  validate_void_fraction(eps);
  fields_.void_fraction = eps;
}

InterphaseSource& GasSolver::interphase_source() {
  if (!source_.active()) {
    source_.implicit_coefficient.assign(grid_.cell_count(), 0.0);
    for (auto& s : source_.explicit_force) s.assign(grid_.cell_count(), 0.0);
  }
  return source_;
}

void GasSolver::validate_source() const {
  if (!source_.active()) return;
  for (std::size_t n = 0; n < grid_.cell_count(); ++n) {
    const Real k = source_.implicit_coefficient[n];
    if (!(std::isfinite(k) && k >= 0))
      throw core::InputError("gas.interphase.implicit_coefficient", fmt::format("{}", k),
                             fmt::format("must be finite and >= 0 (cell {})", n));
  }
}

Real GasSolver::imposed_speed() const {
  // The speeds the boundaries impose and the gravity-wave speed of one cell, sqrt(|g| dx_min):
  // a gas at rest has no speed of its own to measure residuals against.
  Real speed = std::sqrt(gas_.gravity.norm() * grid_.spacing().minCoeff());
  for (const Side& side : boundaries_.sides)
    speed = std::max({speed, side.superficial_velocity, side.wall_velocity.norm()});
  return speed;
}

Real GasSolver::courant_number(Real dt) const {
  Real c = 0;
  for (int a = 0; a < 3; ++a) {
    Real peak = 0;
    for (const Real u : fields_.velocity[a]) peak = std::max(peak, std::abs(u));
    c = std::max(c, peak * dt / grid_.spacing(a));
  }
  return c;
}

StepReport GasSolver::step(Real dt) {
  if (!(std::isfinite(dt) && dt > 0))
    throw core::InputError("gas.time_step", fmt::format("{}", dt), "must be a finite time > 0 s");
  const Real courant = courant_number(dt);
  if (courant > settings_.courant_limit) throw CourantExceeded(dt, courant, settings_.courant_limit);
  ++step_index_;
  apply_fixed_velocities(grid_, boundaries_, 2, fields_);  // the inlet follows eps of the new level
  const StepReport report = iterate(1 / dt, settings_.max_iterations);
  fields_.void_fraction_old = fields_.void_fraction;
  fields_.velocity_old = fields_.velocity;
  return report;
}

StepReport GasSolver::solve_steady() {
  ++step_index_;
  apply_fixed_velocities(grid_, boundaries_, 2, fields_);
  return iterate(0, settings_.max_steady_iterations);
}

StepReport GasSolver::iterate(Real inverse_time_step, int max_iterations) {
  const ThreadsScope chosen(thread_choice_.threads(available_threads()));
  const auto start = std::chrono::steady_clock::now();
  StepReport report = simple_iterations(inverse_time_step, max_iterations);
  thread_choice_.record(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return report;
}

StepReport GasSolver::simple_iterations(Real inverse_time_step, int max_iterations) {
  // A small grid runs its loops serially, but its three momentum equations side by side; a
  // large grid shares each loop among all threads instead.
  const bool small = static_cast<long>(grid_.cell_count()) < kParallelMinimumNodes;
  const int momentum_threads = small ? std::min(3, available_threads()) : 1;
  const int field_threads = static_cast<long>(grid_.cell_count()) >= kParallelMinimumHeavyNodes ? available_threads() : 1;
  const SerialScope serial_on_small_grids(small);
  validate_source();
  StepReport report;
  report.step = step_index_;
  const Real reference_speed = imposed_speed();
  const Real reference_flow = reference_mass_flow(grid_, gas_, boundaries_, reference_speed);
  const MomentumProblem problem{grid_,
                                gas_,
                                boundaries_,
                                source_,
                                inverse_time_step,
                                settings_.velocity_relaxation,
                                settings_.algorithm == PressureVelocityCoupling::simplec,
                                cell_speed_,
                                kSpeedFloorFraction * reference_speed};
  update_mass_fluxes(grid_, gas_, fields_, field_threads);
  for (int it = 1; it <= max_iterations; ++it) {
    report.iterations = it;
    cell_speeds(grid_, fields_, cell_speed_, field_threads);
    solve_momentum(problem, momentum_threads, report, it);
    update_mass_fluxes(grid_, gas_, fields_, field_threads);
    const ScaledResidual c = assemble_pressure_correction(grid_, gas_, boundaries_, inverse_time_step, fields_,
                                                          pressure_system_, reference_flow, field_threads);
    report.continuity_residual = c.value();
    if (!std::isfinite(c.absolute)) throw_at_non_finite(pressure_system_.rhs, report.step, it, -1);
    // The residuals before the correction decide whether this iteration ends the step, so its p'
    // solve knows whether it is the last one.
    const Real worst = std::max({report.momentum_residual[0], report.momentum_residual[1], report.momentum_residual[2],
                                 report.continuity_residual});
    const bool converged = worst < settings_.residual_tolerance;
    const bool last = converged || it == max_iterations;
    pressure_correction_.setZero();
    report.pressure_solver_iterations +=
        pressure_solver_.solve(pressure_system_.matrix(), pressure_system_.rhs, pressure_correction_, field_threads,
                               last ? settings_.pressure_solver_tolerance : settings_.intermediate_pressure_tolerance);
    correct_velocity_and_pressure(grid_, pressure_correction_, settings_.pressure_relaxation, fields_, field_threads);
    update_mass_fluxes(grid_, gas_, fields_, field_threads);
    check_finite(report, it);
    if (converged) {
      report.converged = true;
      break;
    }
  }
  report.mass_flow = mass_flow(grid_, fields_, gas_.density, inverse_time_step);
  report.psi_m = report.mass_flow.psi_m();
  const InterphaseForce exchange = interphase_force(grid_, boundaries_, source_, fields_);
  report.interphase_force = exchange.deposited;
  report.interphase_force_taken_in = exchange.taken_in;
  return report;
}

void GasSolver::solve_momentum(const MomentumProblem& problem, int threads, StepReport& report, int iteration) {
  // Exceptions must not leave an OpenMP region: each axis keeps its own, the first is rethrown.
  std::array<std::exception_ptr, 3> failure;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) if (threads > 1)
  for (int a = 0; a < 3; ++a) {
    try {
      const ScaledResidual r = assemble_momentum(problem, scheme_, a, fields_, *momentum_[a]);
      report.momentum_residual[a] = r.value();
      if (!std::isfinite(r.absolute)) throw_at_non_finite(momentum_[a]->rhs, report.step, iteration, a);
      Vector& x = momentum_solution_[a];
      x = Eigen::Map<const Vector>(fields_.velocity[a].data(), static_cast<Eigen::Index>(fields_.velocity[a].size()));
      momentum_[a]->solve_bicgstab(settings_.momentum_solver_tolerance, x);
      std::copy(x.data(), x.data() + x.size(), fields_.velocity[a].begin());
    } catch (...) {
      failure[static_cast<std::size_t>(a)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& f : failure)
    if (f) std::rethrow_exception(f);
}

void GasSolver::check_finite(const StepReport& report, int iteration) const {
  for (int a = 0; a < 3; ++a) {
    const auto& u = fields_.velocity[a];
    for (std::size_t n = 0; n < u.size(); ++n)
      if (!std::isfinite(u[n]) || std::abs(u[n]) > settings_.velocity_limit)
        throw GasDivergence(report.step, iteration, kVelocityField[a], unravel(face_dims(grid_.cells(), a), n), u[n]);
  }
  for (std::size_t n = 0; n < fields_.pressure.size(); ++n)
    if (!std::isfinite(fields_.pressure[n]))
      throw GasDivergence(report.step, iteration, "gas.pressure", grid_.ijk(n), fields_.pressure[n]);
}

void GasSolver::throw_at_non_finite(const Vector& rhs, long step, int iteration, int axis) const {
  Eigen::Index n = 0;
  while (n + 1 < rhs.size() && std::isfinite(rhs[n])) ++n;
  if (axis < 0) throw GasDivergence(step, iteration, "gas.continuity", grid_.ijk(static_cast<std::size_t>(n)), rhs[n]);
  throw GasDivergence(step, iteration, kVelocityField[axis],
                      unravel(face_dims(grid_.cells(), axis), static_cast<std::size_t>(n)), rhs[n]);
}

Vec3 GasSolver::cell_velocity(const Index3& cell) const {
  return cell_centre_velocity(face_layouts(grid_.cells()), fields_, cell);
}

void GasSolver::set_inlet_velocity(Real superficial_velocity) {
  if (!boundaries_.has_inlet()) throw std::logic_error("set_inlet_velocity: the gas has no inlet");
  BoundarySet changed = boundaries_;
  changed.bottom().superficial_velocity = superficial_velocity;
  validate(changed);
  boundaries_ = changed;
}

}  // namespace cfddem::gas
