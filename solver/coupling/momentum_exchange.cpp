#include "solver/coupling/momentum_exchange.hpp"

#include "solver/interpolation/deposition.hpp"

namespace cfddem::coupling {

namespace {
// Deposits the per-particle momentum and, when given, the implicit coefficients; divides by the cell volume.
void deposit_exchange(const grid::StructuredGrid& g, const void_fraction::CellWeights& weights,
                      const std::vector<core::Real>* c, ExchangeWork& work, gas::InterphaseSource& out) {
  const std::size_t cells = g.cell_count();
  out.implicit_coefficient.assign(cells, 0.0);
  for (auto& f : out.explicit_force) f.assign(cells, 0.0);
  // InsideShare: a particle crossing a wall returns all its momentum to the cells it touches.
  auto& force = work.per_cell;
  force.assign(cells, core::Vec3::Zero());
  interpolation::deposit(weights, work.per_particle, interpolation::Share::InsideShare, force);
  if (c) interpolation::deposit(weights, *c, interpolation::Share::InsideShare, out.implicit_coefficient);
  const core::Real inverse_volume = 1.0 / g.cell_volume();
  for (std::size_t k = 0; k < cells; ++k) {
    out.implicit_coefficient[k] *= inverse_volume;
    for (int a = 0; a < 3; ++a) out.explicit_force[a][k] = force[k][a] * inverse_volume;
  }
}
}  // namespace

void implicit_momentum_exchange(const grid::StructuredGrid& g, const void_fraction::CellWeights& weights,
                                const std::vector<core::Real>& c, const std::vector<core::Vec3>& v,
                                ExchangeWork& work, gas::InterphaseSource& out) {
  const std::size_t n = c.size();
  work.per_particle.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) work.per_particle[i] = c[i] * v[i];
  deposit_exchange(g, weights, &c, work, out);
}

void explicit_momentum_exchange(const grid::StructuredGrid& g, const void_fraction::CellWeights& weights,
                                const std::vector<core::Vec3>& drag, ExchangeWork& work, gas::InterphaseSource& out) {
  const std::size_t n = drag.size();
  work.per_particle.resize(n);
  for (std::size_t i = 0; i < n; ++i) work.per_particle[i] = -drag[i];
  deposit_exchange(g, weights, nullptr, work, out);
}

}  // namespace cfddem::coupling
