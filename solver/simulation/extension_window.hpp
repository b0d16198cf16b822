#pragma once
// Which statistics window an extension of a finished run may take: the run kept the series rows of
// its own window only, so the new window starts no earlier than the old one and holds no time the run
// passed outside it. The run's end t0 is a sum of fluid steps, off its nominal time by round-off that
// grows with the step count (1.9e-12 s after 30,000 steps of 1e-4 s), so it is compared with the
// window's end to half a fluid step, not to an absolute 1e-12.
#include <algorithm>
#include <array>

namespace cfddem::simulation {

inline bool extension_window_fits(const std::array<double, 2>& run_window, const std::array<double, 2>& window,
                                  double run_end, double fluid_time_step) {
  return window[0] >= run_window[0] - 1e-12 && std::min(window[1], run_end) <= run_window[1] + 0.5 * fluid_time_step;
}

}  // namespace cfddem::simulation
