#pragma once
// The literature cases of the seed's Table 4 placed on the reference map (Fig. 12).
#include <vector>

#include "literature/table4_loader.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/verdict.hpp"

namespace cfddem::refmap {

struct CaseVerdict {
  const literature::StudyCase* study;
  Verdict verdict;               // at the printed values, nominal criteria
  bool inside_strict;            // white region at the printed values
  bool inside_seed_precision;    // white region with S_c/d_p and S_d/S_c rounded to two decimals
  bool inside_error_band;        // white region with every criterion at its permissive band edge
  bool method_allowed;           // the method the study used is one Eq. 19 allows ("NS": not judged, true)
};

struct LiteratureCheck {
  std::vector<CaseVerdict> cases;
  int inside_strict = 0;
  int inside_seed_precision = 0;
  int inside_error_band = 0;
  int near_boundary = 0;  // cases with a coordinate inside an error band
  double percent(int count) const { return cases.empty() ? 0.0 : 100.0 * count / static_cast<double>(cases.size()); }
};

// The study cases must outlive the result (verdicts point into them).
LiteratureCheck check_literature(const std::vector<literature::StudyCase>& cases,
                                 const Thresholds& thresholds = kSeedThresholds);

}  // namespace cfddem::refmap
