#include "reports/findings/pressure_traces.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"
#include "studies/signal/summary.hpp"

namespace cfddem::findings {

namespace {

// Rows of (t - the span's start, value - about + offset).
std::vector<std::vector<double>> shifted(const signal::TimeSeries& span, double about, double offset) {
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < span.size(); ++k) rows.push_back({span.time[k] - span.time.front(), span.values[k] - about + offset});
  return rows;
}

}  // namespace

std::string pressure_traces_script(const std::vector<PressureTrace>& runs,
                                   const std::optional<signal::TimeSeries>& experiment) {
  std::string s, plot = "plot ";
  double offset = 0;
  if (experiment && experiment->size() > 0) {
    s += datablock("experiment", shifted(*experiment, 0.0, 0.0));
    plot += "$experiment using 1:2 with lines lw 1.5 lc rgb 'black' title 'experiment (van Wachem et al. 2001)'";
    offset -= kTraceOffset;
  }
  int i = 0;
  for (const auto& run : runs) {
    if (run.window.size() == 0) continue;
    const double mean = signal::summarize(run.window.values).mean;
    const double end = run.window.time.back();
    const auto span = signal::window(run.window, std::max(run.window.time.front(), end - kTraceSeconds), end);
    s += datablock(fmt::format("run{}", i), shifted(span, mean, offset));
    plot += fmt::format("{}$run{} using 1:2 with lines lw 1.2 title '{}'", plot == "plot " ? "" : ", ", i, run.label);
    offset -= kTraceOffset;
    ++i;
  }
  s += fmt::format("set xlabel 't - t_0 [s]'\nset ylabel 'p - mean, offset {:g} Pa per trace [Pa]'\nset grid\n"
                   "set key outside top center horizontal\n",
                   kTraceOffset);
  return s + plot + "\n";
}

}  // namespace cfddem::findings
