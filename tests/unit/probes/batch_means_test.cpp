// Batch means (batch_means.hpp): the batches against sums done directly at the final batch size,
// the interval against its formula, the state written and read back, and the coverage of the
// 95 % intervals of AR(1) means over many seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/core/input_error.hpp"
#include "solver/core/quantiles.hpp"
#include "solver/probes/batch_means.hpp"

using namespace cfddem;
using namespace cfddem::probes;

namespace {

// x_t = mean + s_t, s_t = phi s_{t-1} + e_t, e ~ N(0, 1), started in its stationary law:
// tau_int = (1 + phi) / (1 - phi).
struct Ar1 {
  Ar1(double decay, unsigned seed) : phi(decay), rng(seed) { state = e(rng) / std::sqrt(1 - phi * phi); }
  double next() {
    const double x = state;
    state = phi * state + e(rng);
    return x;
  }
  double phi, state;
  std::mt19937_64 rng;
  std::normal_distribution<double> e{0.0, 1.0};
};

}  // namespace

TEST_CASE("batches are consecutive runs of the samples, doubled in size as 2B fill", "[probes][batch_means]") {
  const int b = 4;
  for (const int n : {3, 7, 8, 9, 16, 17, 31, 57, 64, 200}) {
    BatchMeans batches(2, b);
    for (int t = 0; t < n; ++t) batches.add({double(t), double(t * t)});
    // The smallest power of two m with floor(n / m) < 2B; the batches cover [c m, (c + 1) m).
    std::uint64_t m = 1;
    while (n / m >= 2u * b) m *= 2;
    INFO("n = " << n);
    CHECK(batches.samples() == std::uint64_t(n));
    REQUIRE(batches.batch_size() == m);
    REQUIRE(batches.complete_batches() == int(n / m));
    CHECK(batches.mean(0) == Approx((n - 1) / 2.0));
    for (int c = 0; c < batches.complete_batches(); ++c) {
      double sum = 0, square = 0;
      for (std::uint64_t t = c * m; t < (c + 1) * m; ++t) {
        sum += double(t);
        square += double(t * t);
      }
      CHECK(batches.batch_mean(c, 0) == sum / double(m));  // sums of integers: exact
      CHECK(batches.batch_mean(c, 1) == square / double(m));
    }
  }
}

TEST_CASE("the half-width is t s_B sqrt(m / n), of any linear combination", "[probes][batch_means]") {
  BatchMeans batches(2, 4);
  const double x[] = {1, 4, 2, 8, 5, 7, 3, 0, 6, 9, 2, 2, 11};  // 13 samples: m = 2, six batches, one left over
  for (const double v : x) batches.add({v, 2 * v + 1});
  REQUIRE(batches.batch_size() == 2);
  REQUIRE(batches.complete_batches() == 6);
  const double means[] = {2.5, 5, 6, 1.5, 7.5, 2};
  double mean = 0, square = 0;
  for (const double v : means) mean += v / 6;
  for (const double v : means) square += (v - mean) * (v - mean);
  const double expected = core::student_t_quantile(0.975, 5) * std::sqrt(square / 5) * std::sqrt(2.0 / 13);
  CHECK(half_width(batches, {{0, 1.0}}) == Approx(expected).epsilon(1e-12));
  // 2 x + 1 has twice the half-width; 0.5 q1 - x the constant 0.5, no width.
  CHECK(half_width(batches, {{1, 1.0}}) == Approx(2 * expected).epsilon(1e-12));
  CHECK(half_width(batches, {{1, 0.5}, {0, -1.0}}) == Approx(0.0).margin(1e-12));
  BatchMeans one(1, 3);
  one.add({1.0});
  CHECK(std::isnan(half_width(one, {{0, 1.0}})));
}

TEST_CASE("batch means written and read back continue as if never stopped", "[probes][batch_means]") {
  BatchMeans whole(3), first(3);
  Ar1 a(0.5, 3);
  std::vector<std::vector<double>> samples;
  for (int t = 0; t < 517; ++t) samples.push_back({a.next(), a.next(), a.next()});
  for (int t = 0; t < 300; ++t) first.add(samples[t]);
  core::StateWriter out;
  first.save_state(out);
  core::StateReader in(out.sealed(), "state");
  BatchMeans second(3);
  second.load_state(in);
  for (auto& s : samples) whole.add(s);
  for (int t = 300; t < 517; ++t) second.add(samples[t]);
  CHECK(second.batch_size() == whole.batch_size());
  REQUIRE(second.complete_batches() == whole.complete_batches());
  for (int c = 0; c < whole.complete_batches(); ++c) CHECK(second.batch_mean(c, 2) == whole.batch_mean(c, 2));
  CHECK(half_width(second, {{1, 1.0}}) == half_width(whole, {{1, 1.0}}));
  core::StateReader wrong(out.sealed(), "state");
  BatchMeans other(4);
  CHECK_THROWS_AS(other.load_state(wrong), core::InputError);
}

TEST_CASE("95 % intervals of a correlated mean cover the truth 93-97 % of the time", "[probes][batch_means][coverage]") {
  // tau_int 19 samples; 20,000 samples end in 19 batches of 1,024, long against the correlation.
  const int seeds = 2000;
  int covered = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    BatchMeans batches(1);
    Ar1 a(0.9, 100 + seed);
    for (int t = 0; t < 20000; ++t) batches.add({5.0 + a.next()});
    if (std::abs(batches.mean(0) - 5.0) <= half_width(batches, {{0, 1.0}})) ++covered;
  }
  const double coverage = double(covered) / seeds;  // binomial SD 0.005
  CHECK(coverage > 0.93);
  CHECK(coverage < 0.97);
}
