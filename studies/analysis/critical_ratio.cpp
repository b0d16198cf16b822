#include "studies/analysis/critical_ratio.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace cfddem::analysis {

CriticalRatio critical_ratio(std::vector<SweepPoint> points) {
  std::sort(points.begin(), points.end(), [](const SweepPoint& a, const SweepPoint& b) { return a.ratio < b.ratio; });
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i].ratio == points[i - 1].ratio && points[i].verdict != points[i - 1].verdict) {
      throw std::invalid_argument(fmt::format("critical_ratio: two runs at ratio {:.4g} disagree", points[i].ratio));
    }
  }
  CriticalRatio out;
  for (const auto& p : points)
    if (p.verdict == Verdict::undecided) out.undecided.push_back(p.ratio);
  if (points.size() < 2) {
    out.note = "needs at least two sweep points";
    return out;
  }
  std::size_t first = points.size();  // start of the passing tail
  while (first > 0 && points[first - 1].verdict == Verdict::pass) --first;
  if (first == points.size()) {
    if (points.back().verdict == Verdict::fail) {
      out.note = fmt::format("the largest ratio swept ({:.4g}) fails: the criterion is not met in this sweep",
                             points.back().ratio);
      return out;
    }
    out.note = fmt::format("the largest ratio swept ({:.4g}) is undecided: more precision or larger ratios needed",
                           points.back().ratio);
    // A failing point still bounds the critical ratio from below.
    const auto failing = std::find_if(points.rbegin(), points.rend(), [](const SweepPoint& p) { return p.verdict == Verdict::fail; });
    if (failing != points.rend()) out.note += fmt::format("; the critical one is above {:.4g}, which fails", failing->ratio);
    return out;
  }
  std::size_t failing = first;  // the last failing point below the tail
  for (std::size_t i = 0; i < first; ++i)
    if (points[i].verdict == Verdict::fail) failing = i;
  if (failing == first) {
    out.note = first == 0 ? fmt::format("every ratio swept passes: the critical one is below {:.4g}", points.front().ratio)
                          : fmt::format("no ratio swept fails with confidence (undecided below {:.4g}): the critical one "
                                        "is below {:.4g}",
                                        points[first].ratio, points[first].ratio);
    return out;
  }
  out.found = true;
  out.last_failing = points[failing].ratio;
  out.first_passing = points[first].ratio;
  out.value = 0.5 * (out.last_failing + out.first_passing);
  out.uncertainty = 0.5 * (out.first_passing - out.last_failing);
  for (std::size_t i = 0; i < failing; ++i) {
    if (points[i].verdict == Verdict::pass) {
      out.note = fmt::format("ratio {:.4g} passes below the critical value too (not monotone)", points[i].ratio);
      break;
    }
  }
  return out;
}

double chi(double pcm_peak, double exact_peak) {
  if (!(exact_peak > 0)) throw std::invalid_argument("chi: the exact run's peak pressure must be positive");
  return pcm_peak / exact_peak;
}

}  // namespace cfddem::analysis
