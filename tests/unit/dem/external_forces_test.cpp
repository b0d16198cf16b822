// The coupling hook: implicit drag per seed Eq. 13, m (v^{n+1} - v^n) = (F + c (u - v^{n+1}) + m g) dt.
// For a lone particle its discrete solution is exact: v^n = v_inf + (v^0 - v_inf) q^n with
// q = m / (m + c dt) and v_inf = u + (F + m g) / c, stable for any c dt / m.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>

#include "solver/dem/dem_engine.hpp"

using namespace cfddem::dem;

TEST_CASE("a particle under implicit drag relaxes to u + (F + m g) / c by the exact discrete law") {
  omp_set_num_threads(1);
  DemSettings s;
  s.walls.lo = Vec3::Zero();
  s.walls.hi = Vec3(1.0, 1.0, 1.0);
  s.tangential = TangentialModel::none;
  Particles p;
  p.add(Vec3(0.5, 0.5, 0.5), Vec3(0.1, 0.0, 0.0), 0.5 * 1.545e-3, 1150.0);
  Engine engine(p, s);
  const double m = engine.particles().mass[0], dt = s.time_step;
  const double c = 50.0 * m / dt;  // stiff drag: an explicit update would blow up
  auto& hook = engine.external_forces();
  hook.drag_coefficient[0] = c;
  hook.fluid_velocity[0] = Vec3(0.0, 0.0, 1.0);
  hook.explicit_force[0] = Vec3(0.0, 2e-5, 0.0);
  const Vec3 v_inf = hook.fluid_velocity[0] + (hook.explicit_force[0] + m * s.gravity) / c;
  const double q = m / (m + c * dt);
  engine.run(3);
  const Vec3 expected = v_inf + (Vec3(0.1, 0.0, 0.0) - v_inf) * std::pow(q, 3);
  CHECK((engine.particles().velocity[0] - expected).norm() < 1e-12);
  engine.run(100);
  CHECK((engine.particles().velocity[0] - v_inf).norm() < 1e-12);
}
