#include <catch2/catch.hpp>

#include "solver/coupling/momentum_exchange.hpp"

using namespace cfddem;
using core::Vec3;

namespace {
// Two particles: the first split 30/70 over cells 0 and 1, the second half outside the domain.
void_fraction::CellWeights weights() {
  void_fraction::CellWeights w;
  w.offsets = {0, 2, 3};
  w.cells = {0, 1, 3};
  w.volumes = {0.3, 0.7, 0.5};
  w.particle_volumes = {1.0, 1.0};
  w.outside_volumes = {0.0, 0.5};
  return w;
}
const grid::StructuredGrid kGrid({{0, 0, 0}, {2, 2, 1}}, {2, 2, 1});  // cells of 1 m^3
}  // namespace

TEST_CASE("semi-implicit exchange returns every particle's drag, split by volume", "[coupling][exchange]") {
  const std::vector<core::Real> c{2.0, 4.0};
  const std::vector<Vec3> u{{0, 0, 1}, {0, 0, 3}};
  const std::vector<Vec3> v{{1, 0, 0}, {0, 0, -1}};
  coupling::ExchangeWork work;
  gas::InterphaseSource s;
  coupling::implicit_momentum_exchange(kGrid, weights(), c, v, work, s);
  CHECK(s.implicit_coefficient[0] == Approx(0.6));
  CHECK(s.implicit_coefficient[1] == Approx(1.4));
  CHECK(s.implicit_coefficient[3] == Approx(4.0));  // the inside half carries the whole particle
  CHECK(s.explicit_force[0][1] == Approx(1.4));      // 0.7 * c v_x
  CHECK(s.explicit_force[2][3] == Approx(-4.0));
  // Conservation: -K u + S integrated over the cells is minus the drag sum_i c (u_i - v_i) on the
  // particles, when the gas velocity in each cell is the one the particles saw.
  Vec3 gas_side = Vec3::Zero();
  for (std::size_t k = 0; k < kGrid.cell_count(); ++k) {
    const Vec3 uk = k < 2 ? u[0] : u[1];
    gas_side += -s.implicit_coefficient[k] * uk + Vec3(s.explicit_force[0][k], s.explicit_force[1][k], s.explicit_force[2][k]);
  }
  const Vec3 particle_side = c[0] * (u[0] - v[0]) + c[1] * (u[1] - v[1]);
  CHECK((gas_side + particle_side).norm() < 1e-12);
}

TEST_CASE("explicit exchange is a pure force density, minus the drag the particles received", "[coupling][exchange]") {
  const std::vector<Vec3> drag{{1, 2, 3}, {0, 0, -4}};
  coupling::ExchangeWork work;
  gas::InterphaseSource s;
  coupling::explicit_momentum_exchange(kGrid, weights(), drag, work, s);
  for (const auto k : s.implicit_coefficient) CHECK(k == 0.0);
  CHECK(s.explicit_force[1][0] == Approx(-0.6));  // 0.3 of the first particle's -2
  CHECK(s.explicit_force[2][3] == Approx(4.0));   // the second, all in the cell it touches
  Vec3 total = Vec3::Zero();
  for (std::size_t k = 0; k < kGrid.cell_count(); ++k) total += Vec3(s.explicit_force[0][k], s.explicit_force[1][k], s.explicit_force[2][k]);
  CHECK((total + drag[0] + drag[1]).norm() < 1e-12);
}
