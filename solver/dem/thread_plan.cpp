#include "solver/dem/thread_plan.hpp"

#include <algorithm>


namespace cfddem::dem {

void ThreadPlan::plan(int threads, const std::vector<int>& first, const std::vector<int>& partners,
                      const std::vector<std::uint8_t>& touching) {
  const long n = static_cast<long>(first.size()) - 1;
  // Work estimate: a particle costs its listed pairs, kParticleCost pair-equivalents (walls,
  // integration) and, with contact history, kTouchingCost more for each pair that touched at the
  // last force evaluation: screening a listed pair is cheap, resolving a touching one dear, as a
  // profile of the settled reference bed shows. The measured thread speeds then correct the cuts.
  constexpr long kParticleCost = 3, kTouchingCost = 2;
  const bool weigh_touching = touching.size() == partners.size();
  cost_.resize(static_cast<std::size_t>(n) + 1);
  cost_[0] = 0;
  pair_owner_.resize(partners.size());
  for (long i = 0; i < n; ++i) {
    std::fill(pair_owner_.begin() + first[i], pair_owner_.begin() + first[i + 1], static_cast<int>(i));
    long c = first[i + 1] - first[i] + kParticleCost;
    if (weigh_touching)
      for (int k = first[i]; k < first[i + 1]; ++k) c += kTouchingCost * touching[static_cast<std::size_t>(k)];
    cost_[static_cast<std::size_t>(i) + 1] = cost_[static_cast<std::size_t>(i)] + c;
  }
  if (share_.size() != static_cast<std::size_t>(threads)) {
    share_.assign(threads, 1.0 / threads);
    seconds_.assign(threads, 0.0);
    work_.assign(threads, 0.0);
    steps_since_balance_ = 0;
  }
  spans_ = cut_thread_spans(cost_, share_, first, partners);
}

void ThreadPlan::step_done(const std::vector<int>& first, const std::vector<int>& partners) {
  // The cores of a shared machine do not run at one speed, and which one is slower changes from run
  // to run.
  if (spans_.size() < 2 || ++steps_since_balance_ < kBalanceSteps) return;
  if (balance_thread_shares(seconds_, work_, kBalanceTolerance, share_)) spans_ = cut_thread_spans(cost_, share_, first, partners);
  seconds_.assign(seconds_.size(), 0.0);
  work_.assign(work_.size(), 0.0);
  steps_since_balance_ = 0;
}

std::vector<ThreadSpan> cut_thread_spans(const std::vector<long>& cost, const std::vector<double>& shares,
                                         const std::vector<int>& first, const std::vector<int>& partners) {
  const int threads = static_cast<int>(shares.size());
  const int n = static_cast<int>(cost.size()) - 1;
  const auto total = static_cast<double>(cost[static_cast<std::size_t>(n)]);
  std::vector<ThreadSpan> spans(static_cast<std::size_t>(threads));
  double share = 0.0;
  int cut = 0, earlier_reach = 0;
  for (int t = 0; t < threads; ++t) {
    ThreadSpan& s = spans[t];
    s.lo = cut;
    s.ordered_below = earlier_reach;
    share += shares[t];
    const double target = total * share;
    while (cut < n && static_cast<double>(cost[static_cast<std::size_t>(cut) + 1]) <= target) ++cut;
    if (t == threads - 1) cut = n;
    s.hi = cut;
    s.reach = s.hi;
    for (int k = first[s.lo]; k < first[s.hi]; ++k) s.reach = std::max(s.reach, partners[k] + 1);
    earlier_reach = std::max(earlier_reach, s.reach);
    s.work = static_cast<double>(cost[static_cast<std::size_t>(s.hi)] - cost[static_cast<std::size_t>(s.lo)]);
  }
  return spans;
}

bool balance_thread_shares(const std::vector<double>& seconds, const std::vector<double>& work, double tolerance,
                           std::vector<double>& shares) {
  const auto threads = static_cast<double>(seconds.size());
  double slowest = 0.0, mean = 0.0;
  for (const double s : seconds) {
    if (!(s > 0.0)) return false;
    slowest = std::max(slowest, s);
    mean += s / threads;
  }
  if (slowest <= mean * (1.0 + tolerance)) return false;
  double sum = 0.0;
  for (std::size_t t = 0; t < seconds.size(); ++t) {
    shares[t] = std::max(work[t], 1.0) / seconds[t];  // speed: estimated cost per second
    sum += shares[t];
  }
  for (double& share : shares) share /= sum;
  return true;
}

}  // namespace cfddem::dem
