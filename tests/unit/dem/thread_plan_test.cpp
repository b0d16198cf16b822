// The thread plan's two rules (solver/dem/thread_plan.hpp): spans cut at the threads' shares of the
// running work estimate, and shares that follow the speeds the threads showed.
#include <catch2/catch.hpp>

#include <random>

#include "solver/dem/thread_plan.hpp"

using namespace cfddem::dem;

namespace {
std::vector<long> running_cost(const std::vector<long>& per_particle) {
  std::vector<long> cost(per_particle.size() + 1, 0);
  for (std::size_t i = 0; i < per_particle.size(); ++i) cost[i + 1] = cost[i] + per_particle[i];
  return cost;
}
}  // namespace

TEST_CASE("spans are cut where the running cost reaches each thread's share, reach the highest partner, and order below the earlier reach") {
  // 8 particles of cost 2; particle 0 lists partners 1 and 5, particle 1 lists 2, the rest none.
  const auto cost = running_cost({2, 2, 2, 2, 2, 2, 2, 2});
  const std::vector<int> first{0, 2, 3, 3, 3, 3, 3, 3, 3};
  const std::vector<int> partners{1, 5, 2};
  const auto spans = cut_thread_spans(cost, {0.25, 0.75}, first, partners);
  REQUIRE(spans.size() == 2);
  CHECK(spans[0].lo == 0);
  CHECK(spans[0].hi == 2);     // running cost 4 = 0.25 of 16
  CHECK(spans[0].reach == 6);  // partner 5
  CHECK(spans[0].ordered_below == 0);
  CHECK(spans[0].work == 4.0);
  CHECK(spans[1].lo == 2);
  CHECK(spans[1].hi == 8);
  CHECK(spans[1].reach == 8);
  CHECK(spans[1].ordered_below == 6);  // particles 2-5 also get forces from span 0: span 1 logs its terms for them
  CHECK(spans[1].work == 12.0);
}

TEST_CASE("spans cover every particle once, in order, for any shares") {
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> particle_cost(1, 20);
  std::uniform_real_distribution<double> weight(0.05, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 50;
    std::vector<long> per(static_cast<std::size_t>(n));
    for (auto& c : per) c = particle_cost(rng);
    const auto cost = running_cost(per);
    const int threads = 1 + trial % 4;
    std::vector<double> shares(static_cast<std::size_t>(threads));
    double sum = 0.0;
    for (auto& s : shares) sum += (s = weight(rng));
    for (auto& s : shares) s /= sum;
    const std::vector<int> first(static_cast<std::size_t>(n) + 1, 0);
    const auto spans = cut_thread_spans(cost, shares, first, {});
    REQUIRE(spans.size() == static_cast<std::size_t>(threads));
    CHECK(spans.front().lo == 0);
    CHECK(spans.back().hi == n);
    double work = 0.0;
    for (int t = 0; t < threads; ++t) {
      CHECK(spans[t].lo <= spans[t].hi);
      if (t > 0) CHECK(spans[t].lo == spans[t - 1].hi);
      work += spans[t].work;
    }
    CHECK(work == static_cast<double>(cost.back()));
  }
}

TEST_CASE("shares follow the measured speeds, so that the next window takes equal times") {
  std::vector<double> shares{0.5, 0.5};
  // Equal work, the second thread 1.5 times slower: speeds 10 and 20/3 per second.
  REQUIRE(balance_thread_shares({1.0, 1.5}, {10.0, 10.0}, 0.02, shares));
  CHECK(shares[0] == Approx(0.6).epsilon(1e-14));
  CHECK(shares[1] == Approx(0.4).epsilon(1e-14));
  // Threads of fixed speeds on work cut at those shares now finish together.
  const double speed0 = 10.0, speed1 = 20.0 / 3.0, total = 20.0;
  CHECK(shares[0] * total / speed0 == Approx(shares[1] * total / speed1).epsilon(1e-14));
}

TEST_CASE("shares stay when the threads are within the tolerance or a thread was not timed") {
  std::vector<double> shares{0.3, 0.7};
  CHECK_FALSE(balance_thread_shares({1.0, 1.01}, {3.0, 7.0}, 0.02, shares));  // slowest 0.5 % over the mean
  CHECK_FALSE(balance_thread_shares({0.0, 1.0}, {3.0, 7.0}, 0.02, shares));
  CHECK(shares == std::vector<double>{0.3, 0.7});
  CHECK(balance_thread_shares({1.0, 1.1}, {3.0, 7.0}, 0.02, shares));  // 4.8 % over the mean
  CHECK(shares[0] + shares[1] == Approx(1.0).epsilon(1e-15));
}
