#include "studies/refmap/literature_check.hpp"

#include <algorithm>

namespace cfddem::refmap {

namespace {
constexpr int kSeedDecimals = 2;  // Table 4 prints the ratios to two decimals

bool method_allowed(literature::VoidFractionMethod used, const Verdict& v) {
  const auto allows = [&](Method m) { return std::find(v.methods.begin(), v.methods.end(), m) != v.methods.end(); };
  switch (used) {
    case literature::VoidFractionMethod::pcm: return allows(Method::pcm);
    case literature::VoidFractionMethod::analytical: return allows(Method::analytical);
    case literature::VoidFractionMethod::not_specified: return true;
  }
  return true;
}
}  // namespace

LiteratureCheck check_literature(const std::vector<literature::StudyCase>& cases, const Thresholds& t) {
  LiteratureCheck out;
  for (const auto& c : cases) {
    const MapPoint p{c.cell_to_particle, c.domain_to_cell};
    CaseVerdict v{&c, classify(p, t), in_white_region(p, t), in_white_region(rounded(p, kSeedDecimals), t),
                  in_white_region(p, relaxed(t)), false};
    v.method_allowed = method_allowed(c.method, v.verdict);
    out.inside_strict += v.inside_strict;
    out.inside_seed_precision += v.inside_seed_precision;
    out.inside_error_band += v.inside_error_band;
    out.near_boundary += v.verdict.near_boundary();
    out.cases.push_back(std::move(v));
  }
  return out;
}

}  // namespace cfddem::refmap
