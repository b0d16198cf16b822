#pragma once
// How the engine shares the contact work between threads: each thread owns a span of consecutive
// particles (after the spatial sort, a slab of the bed) and the listed pairs of those particles.
// Pure functions, so the cuts and the balancing rule are tested with exact answers.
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

}  // namespace cfddem::dem
