#pragma once
// Where a sweep crosses a criterion, the way the seed found its critical ratios (3.82 +- 0.02,
// 19.3 +- 0.92, 1.63 +- 0.07): the critical value lies between the last sweep point that fails
// and the first from which every larger one passes; it is quoted as their midpoint with half
// their distance as the uncertainty.
#include <string>
#include <vector>

#include "studies/analysis/equivalence.hpp"

namespace cfddem::analysis {

struct SweepPoint {
  double ratio;     // S_c/d_p or S_d/S_c of the run
  Verdict verdict;  // the run meets the criterion (chi near 1, psi_m small, frequency matched, ...)
  SweepPoint(double r, Verdict v) : ratio(r), verdict(v) {}
  SweepPoint(double r, bool acceptable) : ratio(r), verdict(acceptable ? Verdict::pass : Verdict::fail) {}
};

// With undecided points (equivalence.hpp) the bracket runs from the last point that fails to the
// first of the tail in which every point passes: undecided points between them widen it.
struct CriticalRatio {
  bool found = false;       // a failing point below a passing tail exists
  double value = 0;         // midpoint of the bracketing points
  double uncertainty = 0;   // half their distance
  double last_failing = 0;
  double first_passing = 0;
  std::vector<double> undecided;  // ratios whose verdict was undecided, ascending
  std::string note;         // why nothing was found (all pass, all fail, the tail never settles)
};

// The ratio above which every point passes. Points need not be sorted; equal ratios must agree.
CriticalRatio critical_ratio(std::vector<SweepPoint> points);

// chi = p_max,PCM / p_max,exact (seed): the PCM pressure peaks against the exact method's.
double chi(double pcm_peak_pressure, double exact_peak_pressure);

}  // namespace cfddem::analysis
