// GasSolver::save_state / load_state and PressureSolver's: the checkpoint of the gas half of a run.
#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/gas/gas_solver.hpp"

namespace cfddem::gas {

namespace {
void load_sized(core::StateReader& in, std::vector<Real>& field, const char* what) {
  in.values(field, what, static_cast<long>(field.size()));
}
}  // namespace

void PressureSolver::save_state(core::StateWriter& out) const {
  // The name changes with the section's contents, so a checkpoint of another layout fails here.
  out.section("gas.pressure_solver.kept_work");
  out.value(refactorisations_);
  out.value(first_reused_iterations_);
  out.value(extra_iterations_);
  const bool saved = reuse_ && factorised_;
  out.value(static_cast<std::uint8_t>(saved));
  if (!saved) return;
  // Symmetric, so its CSR arrays are also its CSC arrays (the format of earlier checkpoints).
  const RowMatrix& m = factorised_from_;
  out.value(static_cast<long>(m.rows()));
  out.value(static_cast<long>(m.cols()));
  out.values(std::vector<int>(m.outerIndexPtr(), m.outerIndexPtr() + m.outerSize() + 1));
  out.values(std::vector<int>(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros()));
  out.values(std::vector<Real>(m.valuePtr(), m.valuePtr() + m.nonZeros()));
}

void PressureSolver::load_state(core::StateReader& in) {
  in.section("gas.pressure_solver.kept_work");
  refactorisations_ = in.value<int>();
  const int first_reused = in.value<int>();
  const long extra = in.value<long>();
  if (first_reused < -1 || extra < 0)
    throw core::InputError(in.source(), "pressure solver", "is damaged: a negative count of CG iterations");
  factorised_ = false;
  if (in.value<std::uint8_t>() == 0) return;
  const long rows = in.value<long>(), cols = in.value<long>();
  std::vector<int> outer, inner;
  std::vector<Real> values;
  in.values(outer, "pressure matrix columns", cols + 1);
  in.values(inner, "pressure matrix rows");
  in.values(values, "pressure matrix values", static_cast<long>(inner.size()));
  if (outer.front() != 0 || outer.back() != static_cast<int>(inner.size()))
    throw core::InputError(in.source(), "pressure matrix", "is damaged: its column starts do not span its entries");
  if (rows != cols || rows != static_cast<long>(ldlt_.cell_count()))
    throw core::InputError(in.source(), "pressure matrix", fmt::format("is {} x {}: must be one row and column per cell ({})",
                                                                       rows, cols, ldlt_.cell_count()));
  for (std::size_t c = 0; c + 1 < outer.size(); ++c)
    if (outer[c] > outer[c + 1])
      throw core::InputError(in.source(), "pressure matrix", "is damaged: its column starts decrease");
  for (const int row : inner)
    if (row < 0 || row >= rows) throw core::InputError(in.source(), "pressure matrix", "is damaged: a row lies outside it");
  const RowMatrix saved = Eigen::Map<const RowMatrix>(rows, cols, static_cast<Eigen::Index>(inner.size()), outer.data(),
                                                      inner.data(), values.data());
  const int counted = refactorisations_;
  factorise(saved, 1);  // the factors of the saved matrix (the same for any thread count), not counted again
  refactorisations_ = counted;
  first_reused_iterations_ = first_reused;
  extra_iterations_ = extra;
}

void GasSolver::save_state(core::StateWriter& out) const {
  out.section("gas.fields");
  for (int a = 0; a < 3; ++a) {
    out.values(fields_.velocity[a]);
    out.values(fields_.velocity_old[a]);
    out.values(fields_.mass_flux[a]);
    out.values(fields_.pressure_coefficient[a]);
  }
  out.values(fields_.pressure);
  out.values(fields_.void_fraction);
  out.values(fields_.void_fraction_old);
  out.value(step_index_);
  out.value(boundaries_.has_inlet() ? boundaries_.bottom().superficial_velocity : 0.0);
  pressure_solver_.save_state(out);
}

void GasSolver::load_state(core::StateReader& in) {
  in.section("gas.fields");
  for (int a = 0; a < 3; ++a) {
    load_sized(in, fields_.velocity[a], "gas face velocities");
    load_sized(in, fields_.velocity_old[a], "gas old face velocities");
    load_sized(in, fields_.mass_flux[a], "gas mass fluxes");
    load_sized(in, fields_.pressure_coefficient[a], "gas pressure coefficients");
  }
  load_sized(in, fields_.pressure, "gas pressures");
  load_sized(in, fields_.void_fraction, "gas void fractions");
  load_sized(in, fields_.void_fraction_old, "gas old void fractions");
  step_index_ = in.value<long>();
  const Real inlet = in.value<Real>();
  if (boundaries_.has_inlet()) boundaries_.bottom().superficial_velocity = inlet;
  pressure_solver_.load_state(in);
}

}  // namespace cfddem::gas
