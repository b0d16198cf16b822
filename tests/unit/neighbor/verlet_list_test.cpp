// The Verlet list against the brute-force oracle, over many steps of dense random motion.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <random>
#include <set>

#include "solver/neighbor/brute_force_pairs.hpp"
#include "solver/neighbor/verlet_list.hpp"

using cfddem::core::Vec3;
using cfddem::neighbor::Bounds;
using cfddem::neighbor::VerletList;
using Pairs = std::vector<std::pair<int, int>>;

namespace {
Pairs listed(const VerletList& list) {
  Pairs out;
  for (int i = 0; i + 1 < static_cast<int>(list.first().size()); ++i)
    for (int k = list.first()[i]; k < list.first()[i + 1]; ++k) out.emplace_back(i, list.partners()[k]);
  return out;
}

struct DenseGas {
  Bounds box{Vec3::Zero(), Vec3(0.02, 0.008, 0.02)};
  std::vector<Vec3> x;
  std::vector<double> r;
  std::vector<Vec3> v;
  std::mt19937 rng{11};

  explicit DenseGas(int n) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < n; ++i) {
      r.push_back(0.6e-3 + 0.3e-3 * u(rng));  // polydisperse: per-pair cut-offs differ
      x.emplace_back(0.02 * u(rng), 0.008 * u(rng), 0.02 * u(rng));
      v.emplace_back(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    }
  }
  // A random walk with persistent velocity, reflected at the box faces.
  void move(double step) {
    std::normal_distribution<double> kick(0.0, 0.3);
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int a = 0; a < 3; ++a) v[i][a] += kick(rng);
      x[i] += step * v[i].normalized();
      for (int a = 0; a < 3; ++a) {
        if (x[i][a] < box.lo[a]) { x[i][a] = 2 * box.lo[a] - x[i][a]; v[i][a] = -v[i][a]; }
        if (x[i][a] > box.hi[a]) { x[i][a] = 2 * box.hi[a] - x[i][a]; v[i][a] = -v[i][a]; }
      }
    }
  }
};
}  // namespace

TEST_CASE("right after a build the Verlet list is exactly the brute-force pair set") {
  DenseGas gas(600);  // about 0.4 solid fraction
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    VerletList list(gas.box, 0.3e-3, 0.9e-3);
    list.build(gas.x, gas.r);
    CHECK(listed(list) == cfddem::neighbor::brute_force_pairs(gas.x, gas.r, 0.3e-3));
    CHECK(list.pair_count() > 1000);
  }
}

TEST_CASE("with the displacement trigger no touching pair is ever missing, over many steps of dense motion") {
  DenseGas gas(600);
  const double skin = 0.3e-3;
  VerletList list(gas.box, skin, 0.9e-3);
  long rebuilds = 0, checked_steps = 0, touching_pairs = 0;
  for (int step = 0; step < 400; ++step) {
    if (list.needs_rebuild(gas.x)) {
      omp_set_num_threads(1 + step % 2);
      list.build(gas.x, gas.r);
      ++rebuilds;
      REQUIRE(listed(list) == cfddem::neighbor::brute_force_pairs(gas.x, gas.r, skin));
    }
    const Pairs have = listed(list);
    const std::set<std::pair<int, int>> have_set(have.begin(), have.end());
    for (const auto& pair : cfddem::neighbor::brute_force_pairs(gas.x, gas.r, 0.0)) {
      REQUIRE(have_set.count(pair) == 1);
      ++touching_pairs;
    }
    ++checked_steps;
    gas.move(0.02e-3);
  }
  CHECK(rebuilds > 20);   // the motion really invalidates the list many times
  CHECK(rebuilds < 200);  // ... and the skin really saves rebuilds
  CHECK(touching_pairs > 100 * checked_steps);
}

TEST_CASE("the trigger fires exactly beyond half the skin") {
  std::vector<Vec3> x{Vec3(0.01, 0.004, 0.01), Vec3(0.012, 0.004, 0.01)};
  const std::vector<double> r{0.5e-3, 0.5e-3};
  VerletList list({Vec3::Zero(), Vec3(0.02, 0.008, 0.02)}, 0.4e-3, 0.5e-3);
  CHECK(list.needs_rebuild(x));
  list.build(x, r);
  x[1][0] += 0.199e-3;
  CHECK_FALSE(list.needs_rebuild(x));
  x[1][0] += 0.002e-3;
  CHECK(list.needs_rebuild(x));
}
