#include "solver/coupling/momentum_exchange.hpp"

#include "solver/interpolation/deposition.hpp"

namespace cfddem::coupling {

void momentum_exchange(const CouplingSettings& s, const grid::StructuredGrid& g,
                       const void_fraction::CellWeights& weights, const std::vector<core::Real>& c,
                       const std::vector<core::Vec3>& u, const std::vector<core::Vec3>& v,
                       ExchangeWork& work, gas::InterphaseSource& out) {
  const std::size_t cells = g.cell_count();
  const std::size_t n = c.size();
  const bool implicit = s.drag_coupling == DragCoupling::semi_implicit;
  out.implicit_coefficient.assign(cells, 0.0);
  for (auto& f : out.explicit_force) f.assign(cells, 0.0);
  work.per_particle.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    work.per_particle[i] = implicit ? core::Vec3(c[i] * v[i]) : core::Vec3(-c[i] * (u[i] - v[i]));
  }
  // InsideShare: a particle crossing a wall returns all its momentum to the cells it touches.
  auto& force = work.per_cell;
  force.assign(cells, core::Vec3::Zero());
  interpolation::deposit(weights, work.per_particle, interpolation::Share::InsideShare, force);
  if (implicit) interpolation::deposit(weights, c, interpolation::Share::InsideShare, out.implicit_coefficient);
  const core::Real inverse_volume = 1.0 / g.cell_volume();
  for (std::size_t k = 0; k < cells; ++k) {
    out.implicit_coefficient[k] *= inverse_volume;
    for (int a = 0; a < 3; ++a) out.explicit_force[a][k] = force[k][a] * inverse_volume;
  }
}

}  // namespace cfddem::coupling
