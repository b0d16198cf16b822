// The engine on a small collapsing bed: 1, 2 and 3 threads give the same bytes (each particle's
// forces are summed in list order whatever the split, dem_engine.hpp), and the contacts the engine finds through its Verlet list (rebuilt on the
// displacement trigger, particles re-sorted by cell) are exactly those a brute-force search finds.
#include <catch2/catch.hpp>

#include <algorithm>
#include <omp.h>

#include "solver/dem/poured_bed.hpp"
#include "solver/dem/dem_engine.hpp"
#include "solver/neighbor/brute_force_pairs.hpp"

using namespace cfddem::dem;

namespace {
Engine small_bed(TangentialModel tangential, double rolling, double near_skin = DemSettings{}.near_skin) {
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
  s.near_skin = near_skin;
  return Engine(poured_bed(pour), s);
}

}  // namespace

TEST_CASE("1, 2 and 3 threads give the same bytes, for every tangential and rolling model") {
  struct Models {
    TangentialModel tangential;
    double rolling;
  };
  for (const Models m : {Models{TangentialModel::spring_history, 0.05}, Models{TangentialModel::viscous, 0.0},
                         Models{TangentialModel::none, 0.0}}) {
    omp_set_num_threads(1);
    Engine one = small_bed(m.tangential, m.rolling);
    one.run(800);
    const auto reference = one.particles();
    CHECK(one.list_builds() > 2);
    for (const int threads : {2, 3}) {
      omp_set_num_threads(threads);
      Engine many = small_bed(m.tangential, m.rolling);
      // Short runs, as the coupled solver makes them: the spans are cut anew at each run.
      for (int part = 0; part < 8; ++part) many.run(100);
      const auto& p = many.particles();
      INFO(threads << " threads, tangential model " << static_cast<int>(m.tangential));
      CHECK(p.id == reference.id);
      CHECK(p.position == reference.position);
      CHECK(p.velocity == reference.velocity);
      CHECK(p.angular_velocity == reference.angular_velocity);
      CHECK(p.force == reference.force);
    }
    omp_set_num_threads(1);
  }
}

TEST_CASE("the engine's contacts equal a brute-force search after many steps of a collapsing bed") {
  for (const auto model : {TangentialModel::none, TangentialModel::spring_history}) {
    // Two threads once (parallel list build and force spans), one thread once: OpenMP threads on a
    // loaded 2-core CI machine cost far more than they save at 1500 particles.
    omp_set_num_threads(model == TangentialModel::none ? 2 : 1);
    Engine engine = small_bed(model, 0.0);
    for (int round = 0; round < 20; ++round) {
      engine.run(150);
      const auto& p = engine.particles();
      // The contacts were found at the last force evaluation, before the last drift: compare with
      // the positions one step back.
      std::vector<Vec3> before(p.size());
      for (std::size_t i = 0; i < p.size(); ++i) before[i] = p.position[i] - p.velocity[i] * engine.settings().time_step;
      std::vector<std::pair<int, int>> expected;
      for (const auto& [i, j] : cfddem::neighbor::brute_force_pairs(before, p.radius, 0.0))
        expected.emplace_back(std::min(p.id[i], p.id[j]), std::max(p.id[i], p.id[j]));
      std::sort(expected.begin(), expected.end());
      INFO("round " << round << ", tangential model " << static_cast<int>(model));
      REQUIRE_FALSE(expected.empty());
      CHECK(engine.pair_contacts() == static_cast<long>(expected.size()));
      if (model == TangentialModel::spring_history) {  // the pairs themselves, not only their number
        auto found = engine.touching_pairs();
        std::sort(found.begin(), found.end());
        CHECK(found == expected);
      }
    }
    omp_set_num_threads(1);
    CHECK(engine.list_builds() > 5);
  }
}

TEST_CASE("the near list changes which pairs are screened, never the bytes") {
  // near_skin = skin: the near list is the whole list (the old loop); 2 um: rebuilt almost every
  // step. Two threads, short runs: spans cut anew each run, the near list outliving them.
  omp_set_num_threads(2);
  for (const auto model : {TangentialModel::spring_history, TangentialModel::viscous}) {
    const double skin = DemSettings{}.skin;
    Engine whole = small_bed(model, 0.0, skin);
    for (int part = 0; part < 6; ++part) whole.run(100);
    for (const double near_skin : {2e-6, DemSettings{}.near_skin}) {
      Engine near = small_bed(model, 0.0, near_skin);
      for (int part = 0; part < 6; ++part) near.run(100);
      INFO("near skin " << near_skin << " m, tangential model " << static_cast<int>(model));
      CHECK(near.list_builds() == whole.list_builds());
      CHECK(near.near_list_builds() > whole.near_list_builds());
      CHECK(near.near_pairs() < whole.near_pairs());
      CHECK(near.particles().position == whole.particles().position);
      CHECK(near.particles().velocity == whole.particles().velocity);
      CHECK(near.particles().angular_velocity == whole.particles().angular_velocity);
      CHECK(near.particles().force == whole.particles().force);
      CHECK(near.touching_pairs() == whole.touching_pairs());
    }
    // With near_skin = skin the near list is the list: built once per list build.
    CHECK(whole.near_list_builds() == whole.list_builds());
    CHECK(whole.near_pairs() == whole.listed_pairs());
  }
  omp_set_num_threads(1);
}
