#include "solver/gas/thread_chooser.hpp"

#include <algorithm>

namespace cfddem::gas {

namespace {
double median(std::vector<double> v) {
  const auto middle = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), middle, v.end());
  return *middle;
}
}  // namespace

ThreadChooser::ThreadChooser(Settings settings) : settings_(settings), interval_(settings.first_interval) {}

int ThreadChooser::threads(int most) {
  timing_ = !fixed_ && most > 1;
  if (!timing_) return std::max(most, 1);
  if (most != most_ || incumbent_ == 0) {  // a new setting: start over with all of it
    most_ = most;
    incumbent_ = most;
    trial_ = false;
    recent_.clear();
    steps_since_trial_ = 0;
    interval_ = settings_.first_interval;
  }
  if (!trial_ && steps_since_trial_ >= interval_ && static_cast<int>(recent_.size()) == settings_.trial_steps) {
    trial_ = true;
    trial_times_.clear();
  }
  return trial_ ? alternative() : incumbent_;
}

void ThreadChooser::record(double seconds) {
  if (!timing_) return;
  timing_ = false;
  if (!trial_) {
    recent_.push_back(seconds);
    if (static_cast<int>(recent_.size()) > settings_.trial_steps) recent_.erase(recent_.begin());
    ++steps_since_trial_;
    return;
  }
  trial_times_.push_back(seconds);
  if (static_cast<int>(trial_times_.size()) < settings_.trial_steps) return;
  if (median(trial_times_) < settings_.margin * median(recent_)) {
    incumbent_ = alternative();
    interval_ = settings_.first_interval;
    ++switches_;
  } else {
    interval_ = std::min(2 * interval_, settings_.longest_interval);
  }
  trial_ = false;
  steps_since_trial_ = 0;
  recent_.clear();
}

}  // namespace cfddem::gas
