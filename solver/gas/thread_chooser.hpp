#pragma once
// How many threads the gas solver's steps take, chosen by timing them. Two threads pay on cores
// of their own; where the cores are shared with other work, a step's many short parallel regions
// (every CG iteration on kept p' factors forks and joins) each wait for whichever thread was
// descheduled, and one thread ran the spouted bed's gas four times faster beside three campaign
// runs (README, campaign 8). The gas gives the same bytes on any thread count
// (tests/unit/gas/gas_threads_test.cpp), so the choice changes the speed alone.
//
// The rule: run with the threads given; every `interval` steps try the other count (all or one)
// for `trial_steps` steps and keep it if the median of its step times is below `margin` times the
// median of the steps just before the trial. A trial that loses doubles the interval (up to
// `longest_interval`), so a right choice costs well under 1 % once settled; a switch resets it.
// Medians, so that a step that refactorises p' (tens of solves' worth) decides nothing.
#include <vector>

namespace cfddem::gas {

class ThreadChooser {
 public:
  struct Settings {
    int trial_steps = 8;
    int first_interval = 32;
    int longest_interval = 8192;
    double margin = 0.9;
  };

  ThreadChooser() : ThreadChooser(Settings{}) {}
  explicit ThreadChooser(Settings settings);

  // The threads for the next step, given the `most` the caller may use (the OpenMP setting).
  int threads(int most);
  // The wall time of the step just taken with what threads() returned.
  void record(double seconds);
  // Fixed: threads() returns `most` (a benchmark timing a thread count it names).
  void fix(bool fixed) noexcept { fixed_ = fixed; }
  int switches() const noexcept { return switches_; }

 private:
  int alternative() const noexcept { return incumbent_ == 1 ? most_ : 1; }  // the count a trial tries
  Settings settings_;
  bool fixed_ = false;
  int most_ = 1;
  int incumbent_ = 0;  // 0: not chosen yet (all)
  bool trial_ = false;
  bool timing_ = false;  // the last threads() is to be recorded
  int steps_since_trial_ = 0;
  int interval_;
  int switches_ = 0;
  std::vector<double> recent_, trial_times_;
};

}  // namespace cfddem::gas
