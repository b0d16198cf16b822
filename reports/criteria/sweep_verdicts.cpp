#include "reports/criteria/sweep_verdicts.hpp"

#include <stdexcept>

#include "reports/criteria/pcm_verdict.hpp"
#include "reports/criteria/resolution_verdict.hpp"

namespace cfddem::criteria {

std::vector<analysis::SweepPoint> sweep_points(const std::string& study, const std::vector<results::RunMetrics>& runs) {
  std::vector<analysis::SweepPoint> sweep;
  if (study == "pcm_critical") {
    for (const auto& p : pcm_points(runs)) sweep.emplace_back(p.cell_to_particle, p.verdict);
    return sweep;
  }
  if (study != "domain_resolution" && study != "lower_limit")
    throw std::invalid_argument("sweep_points: no sweep criterion for the study kind " + study);
  if (runs.empty()) return sweep;
  const bool by_domain = study == "domain_resolution";
  std::vector<const results::RunMetrics*> all;
  for (const auto& r : runs) all.push_back(&r);
  const Reference judge = judging_reference(by_domain, all);
  for (const auto& r : runs) sweep.emplace_back(by_domain ? r.domain_to_cell : r.cell_to_particle, matches(r, judge));
  return sweep;
}

}  // namespace cfddem::criteria
