#pragma once
// How the engine shares the contact work between threads: each thread owns a span of consecutive
// particles (after the spatial sort, a slab of the bed) and the listed pairs of those particles.
// The cuts and the balancing rule are pure functions, tested with exact answers; ThreadPlan keeps
// the engine's plan between steps.
#include <cstdint>
#include <vector>

namespace cfddem::dem {

struct ThreadSpan {
  int lo, hi, reach;  // owns particles [lo, hi), writes forces into [lo, reach)
  // Earlier threads write forces into [0, ordered_below) (the largest of their reaches). This
  // thread's terms for those particles must come after theirs, so it logs them and the engine adds
  // the logs in thread order once all threads are done: every particle's terms are then summed in
  // list order, the same for any split (dem_engine.hpp).
  int ordered_below;
  double work;  // estimated cost of its contacts per step
};

// Spans over particles [0, n), n = cost.size() - 1, where cost is the running work estimate
// (cost[i] of particles [0, i)): span t ends at the first particle where the running cost exceeds
// (shares[0] + ... + shares[t]) cost[n]; the last one ends at n. reach is one past the highest
// partner of its pairs (partners[first[i] .. first[i+1]) of particle i), at least hi;
// ordered_below is the largest reach of the spans before (0 for the first).
std::vector<ThreadSpan> cut_thread_spans(const std::vector<long>& cost, const std::vector<double>& shares,
                                         const std::vector<int>& first, const std::vector<int>& partners);

// Shares in proportion to the speeds the threads showed (work[t] / seconds[t]), if the slowest
// thread took more than `tolerance` longer than the mean; true if the shares changed. Unchanged
// when some thread has no time measured.
bool balance_thread_shares(const std::vector<double>& seconds, const std::vector<double>& work, double tolerance,
                           std::vector<double>& shares);

// The engine's split of its contact work: the work estimate over the particles, the spans cut at
// the threads' shares of it, the particle each listed pair belongs to, and the shares, which follow
// the speeds the threads show (so the split depends on timing; the engine's arithmetic does not).
class ThreadPlan {
 public:
  // After a list build or at the start of a run, for `threads` threads (at least 1): the pairs of
  // particle i are partners[first[i] .. first[i+1]); `touching` flags the pairs that touched at the
  // last force evaluation (empty without contact history).
  void plan(int threads, const std::vector<int>& first, const std::vector<int>& partners,
            const std::vector<std::uint8_t>& touching);
  // Until the next plan(), spans() is empty.
  void invalidate() noexcept { spans_.clear(); }

  const std::vector<ThreadSpan>& spans() const noexcept { return spans_; }
  const std::vector<int>& pair_owner() const noexcept { return pair_owner_; }

  // Thread t spent `seconds` on its span's contacts in one step.
  void record(int t, double seconds) {
    seconds_[static_cast<std::size_t>(t)] += seconds;
    work_[static_cast<std::size_t>(t)] += spans_[static_cast<std::size_t>(t)].work;
  }
  // After each step: every kBalanceSteps steps the shares follow the threads' speeds over them.
  void step_done(const std::vector<int>& first, const std::vector<int>& partners);

 private:
  static constexpr int kBalanceSteps = 50;
  static constexpr double kBalanceTolerance = 0.02;
  std::vector<ThreadSpan> spans_;
  std::vector<int> pair_owner_;
  std::vector<long> cost_;       // running work estimate over the particles
  std::vector<double> share_;    // each thread's fraction of the estimated work; kept across plans
  std::vector<double> seconds_;  // each thread's contact seconds since the last balance
  std::vector<double> work_;     // and the estimated cost it did in them
  int steps_since_balance_ = 0;
};

}  // namespace cfddem::dem
