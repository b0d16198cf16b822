#pragma once
// Seed Fig. 8/10 analog: the pressure 45 mm up, one trace per grid, offset 400 Pa each, the
// experiment's on top. Each trace is the last kTraceSeconds of its run's statistics window, drawn
// about the whole window's mean (the mean its SD is taken about).
#include <optional>
#include <string>
#include <vector>

#include "studies/signal/time_series.hpp"

namespace cfddem::findings {

// The experiment's digitised trace is 3 s long; an adaptive run's window of up to 29 s drawn whole
// in one figure leaves no bubble cycle to be seen.
inline constexpr double kTraceSeconds = 3.0;
inline constexpr double kTraceOffset = 400.0;  // Pa between traces

struct PressureTrace {
  std::string label;           // the key's title, e.g. "S_d/S_c = 6.32"
  signal::TimeSeries window;   // the run's series over its whole statistics window
};

// The gnuplot script; `experiment` is already about its mean.
std::string pressure_traces_script(const std::vector<PressureTrace>& runs,
                                   const std::optional<signal::TimeSeries>& experiment);

}  // namespace cfddem::findings
