// The gas's thread choice against a clock whose step times the test sets: it keeps the faster count,
// follows a change of load, ignores single slow steps, and costs little once settled.
#include <catch2/catch.hpp>

#include <functional>

#include "solver/gas/thread_chooser.hpp"

using cfddem::gas::ThreadChooser;

namespace {
struct Tally {
  long steps_on_one = 0, steps_on_all = 0;
};

// `steps` steps on `most` threads, each taking cost(step, threads) seconds.
Tally run(ThreadChooser& chooser, int most, long steps, long first, const std::function<double(long, int)>& cost) {
  Tally t;
  for (long n = first; n < first + steps; ++n) {
    const int threads = chooser.threads(most);
    REQUIRE((threads == 1 || threads == most));
    (threads == 1 ? t.steps_on_one : t.steps_on_all) += 1;
    chooser.record(cost(n, threads));
  }
  return t;
}
}  // namespace

TEST_CASE("the chooser keeps all threads where they are faster, at a small cost", "[gas][threads]") {
  ThreadChooser chooser;
  const auto quiet = [](long, int threads) { return threads == 1 ? 1.0 : 0.7; };
  const Tally t = run(chooser, 2, 100000, 0, quiet);
  CHECK(chooser.switches() == 0);
  // Trials of one thread: 8 steps after 32, 64, ... up to every 8192 steps.
  CHECK(t.steps_on_one <= 8 * (9 + 100000 / 8192 + 1));
  CHECK(static_cast<double>(t.steps_on_one) / 100000 < 0.01);
}

TEST_CASE("the chooser moves to one thread on shared cores and back when they free up", "[gas][threads]") {
  ThreadChooser chooser;
  const auto shared = [](long, int threads) { return threads == 1 ? 1.0 : 4.0; };
  const Tally a = run(chooser, 2, 2000, 0, shared);
  CHECK(chooser.switches() == 1);
  CHECK(a.steps_on_all <= 32 + 8 * 6);  // until the first trial, then failed trials of two
  // The cores free up: two threads win the next trial, within the longest interval.
  const auto quiet = [](long, int threads) { return threads == 1 ? 1.0 : 0.6; };
  const Tally b = run(chooser, 2, 9000, 2000, quiet);
  CHECK(chooser.switches() == 2);
  CHECK(b.steps_on_all > 0);
  const Tally c = run(chooser, 2, 1000, 11000, quiet);
  CHECK(c.steps_on_one <= 8 * 5);
}

TEST_CASE("a step that refactorises, however slow, does not make the chooser switch", "[gas][threads]") {
  ThreadChooser chooser;
  // Every 5th step costs 40 times the others on whichever count runs it; all threads stay faster.
  const auto spiky = [](long n, int threads) { return (threads == 1 ? 1.0 : 0.8) * (n % 5 == 0 ? 40.0 : 1.0); };
  run(chooser, 2, 50000, 0, spiky);
  CHECK(chooser.switches() == 0);
  // Nor does a difference inside the margin (5 %) make it move.
  ThreadChooser close;
  run(close, 2, 50000, 0, [](long, int threads) { return threads == 1 ? 0.95 : 1.0; });
  CHECK(close.switches() == 0);
}

TEST_CASE("a fixed chooser, or one thread to choose from, gives what it is given", "[gas][threads]") {
  ThreadChooser fixed;
  fixed.fix(true);
  const Tally t = run(fixed, 3, 5000, 0, [](long, int threads) { return threads == 1 ? 1.0 : 9.0; });
  CHECK(t.steps_on_one == 0);
  CHECK(fixed.switches() == 0);
  ThreadChooser single;
  const Tally s = run(single, 1, 5000, 0, [](long, int) { return 1.0; });
  CHECK(s.steps_on_one == 5000);
}
