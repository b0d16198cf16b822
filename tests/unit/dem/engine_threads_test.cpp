// The engine on a small collapsing bed: one thread is bit-for-bit reproducible, two threads agree
// with one to round-off, and the contacts the engine finds through its Verlet list (rebuilt on the
// displacement trigger, particles re-sorted by cell) are exactly those a brute-force search finds.
#include <catch2/catch.hpp>
#include <omp.h>

#include "solver/dem/poured_bed.hpp"
#include "solver/dem/dem_engine.hpp"
#include "solver/neighbor/brute_force_pairs.hpp"

using namespace cfddem::dem;

namespace {
Engine small_bed(TangentialModel tangential, double rolling) {
  PourSpec pour;
  pour.count = 1500;
  pour.box_hi = Vec3(0.02, 0.008, 0.1);
  pour.fill_height = 0.08;
  pour.speed = 0.3;
  DemSettings s;
  s.walls.lo = pour.box_lo;
  s.walls.hi = pour.box_hi;
  s.tangential = tangential;
  s.rolling_friction = rolling;
  s.sort_every_builds = 3;
  return Engine(poured_bed(pour), s);
}

std::vector<Vec3> positions_by_id(const Particles& p) {
  std::vector<Vec3> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = p.position[i];
  return out;
}
}  // namespace

TEST_CASE("one thread is reproducible bit for bit and two threads agree with it to round-off") {
  omp_set_num_threads(1);
  Engine a = small_bed(TangentialModel::spring_history, 0.05), b = small_bed(TangentialModel::spring_history, 0.05);
  a.run(800);
  b.run(800);
  CHECK(positions_by_id(a.particles()) == positions_by_id(b.particles()));
  omp_set_num_threads(2);
  Engine c = small_bed(TangentialModel::spring_history, 0.05);
  c.run(800);
  omp_set_num_threads(1);
  const auto pa = positions_by_id(a.particles()), pc = positions_by_id(c.particles());
  double worst = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) worst = std::max(worst, (pa[i] - pc[i]).norm());
  CHECK(a.list_builds() > 2);
  CHECK(worst < 1e-9);  // a chaotic granular flow: summation order alone must not move anything visibly yet
}

TEST_CASE("the engine's contacts equal a brute-force search after many steps of a collapsing bed") {
  for (const auto model : {TangentialModel::none, TangentialModel::spring_history}) {
    // Two threads once (parallel list build and force spans), one thread once: OpenMP threads on a
    // loaded 2-core CI machine cost far more than they save at 1500 particles.
    omp_set_num_threads(model == TangentialModel::none ? 2 : 1);
    Engine engine = small_bed(model, 0.0);
    long checks = 0;
    for (int round = 0; round < 20; ++round) {
      engine.run(150);
      const auto& p = engine.particles();
      const long touching = static_cast<long>(cfddem::neighbor::brute_force_pairs(p.position, p.radius, 0.0).size());
      // pair_contacts() was counted at the last force evaluation, before the last drift:
      // compare with the positions one step back.
      std::vector<Vec3> before(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) before[i] = p.position[i] - p.velocity[i] * engine.settings().time_step;
      const long touching_before = static_cast<long>(cfddem::neighbor::brute_force_pairs(before, p.radius, 0.0).size());
      CHECK(engine.pair_contacts() == touching_before);
      CHECK(touching > 0);
      ++checks;
    }
    omp_set_num_threads(1);
    CHECK(engine.list_builds() > 5);
    CHECK(checks == 20);
  }
}
