#include "reports/findings/campaign_findings.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "reports/findings/adaptive_table.hpp"
#include "reports/findings/under_way_table.hpp"
#include "reports/findings/pcm_findings.hpp"
#include "reports/findings/profile_findings.hpp"
#include "reports/findings/resolution_findings.hpp"
#include "reports/findings/runs_table.hpp"
#include "reports/findings/term_audit_findings.hpp"
#include "studies/refmap/thresholds_file.hpp"

namespace cfddem::findings {

CampaignFindings convection_findings(const CampaignContext& context);
CampaignFindings speed_error_findings(const CampaignContext& context);

std::string CampaignContext::figure_name(const std::string& what) const {
  const std::string tag = folder_tag.empty() ? std::string() : "_" + folder_tag;
  return (figure_folder / fmt::format("{}_{}{}_{}.png", campaign.name, profile.name, tag, what)).string();
}

std::string CampaignContext::campaign_label() const {
  return folder_tag.empty() ? campaign.name : campaign.name + " in " + folder_tag;
}

const results::RunResult& CampaignContext::run_of(const results::RunMetrics& metrics) const {
  for (const auto& r : profile.runs) {
    if (r.id == metrics.id) return r;
  }
  throw std::logic_error("no run " + metrics.id + " in profile " + profile.name);
}

refmap::Criterion seed_value(Criterion c) {
  switch (c) {
    case Criterion::pcm: return refmap::kSeedThresholds.pcm;
    case Criterion::domain_resolution: return refmap::kSeedThresholds.domain_resolution;
    case Criterion::lower: return refmap::kSeedThresholds.lower;
  }
  return {};
}

std::string criterion_name(Criterion c) {
  switch (c) {
    case Criterion::pcm: return "(S_c/d_p)_PCM";
    case Criterion::domain_resolution: return "(S_d/S_c)_DR";
    case Criterion::lower: return "(S_c/d_p)_CFD-DEM";
  }
  return "?";
}

namespace {

// What the profile ran: its window, or each run's own for an adaptive one, and its runs' states.
std::string opening(const CampaignContext& c, bool adaptive) {
  const auto& p = c.profile;
  if (c.runs.empty())
    return fmt::format("Campaign `{}`, profile `{}`: no run has finished yet. {}", c.campaign.name, p.name, run_states(p));
  if (adaptive)
    return fmt::format("Campaign `{}`, profile `{}` (adaptive): each run to its own duration, statistics from {:g} s to "
                       "its end. {}", c.campaign.name, p.name, p.statistics_window[0], run_states(p));
  return fmt::format("Campaign `{}`, profile `{}`: {:g} s simulated per run, statistics over {:g}-{:g} s. {}",
                     c.campaign.name, p.name, p.duration, p.statistics_window[0], p.statistics_window[1], run_states(p));
}

}  // namespace

CampaignFindings campaign_findings(const CampaignContext& c) {
  CampaignFindings out;
  const auto& study = c.campaign.study;
  if (study == "pcm_critical") out = pcm_critical_findings(c);
  else if (study == "flow_regimes") out = flow_regime_findings(c);
  else if (study == "domain_resolution") out = domain_resolution_findings(c);
  else if (study == "lower_limit") out = lower_limit_findings(c);
  else if (study == "convection") out = convection_findings(c);
  else if (study == "speed_error") out = speed_error_findings(c);
  else if (study == "term_audit") out = term_audit_findings(c);
  else if (study == "published_profiles") out = published_profile_findings(c);
  else out.sections.push_back({"Campaign " + c.campaign.name, {}});
  auto& first = out.sections.front();
  const auto adaptive = adaptive_table(c);
  first.paragraph(opening(c, adaptive.has_value()));
  first.table(runs_table(c));
  if (adaptive) {
    first.paragraph(adaptive_cost(c));
    first.table(*adaptive);
  }
  if (auto under_way = under_way_table(c)) first.table(std::move(*under_way));
  std::string stopped;
  if (auto refinement = refinement_table(c, stopped)) first.table(std::move(*refinement));
  return out;
}

nlohmann::json measured_thresholds(const std::vector<CriticalFinding>& found) {
  refmap::Thresholds t = refmap::kSeedThresholds;
  nlohmann::json sources = {{"pcm_cell_to_particle", "seed"}, {"domain_to_cell", "seed"}, {"min_cell_to_particle", "seed"}};
  for (const auto& f : found) {
    if (!f.measured.found) continue;
    const refmap::Criterion m{f.measured.value, f.measured.uncertainty};
    const auto source = fmt::format("campaign {} ({}): {}", f.campaign, f.profile, f.label);
    const auto take = [&](refmap::Criterion& into, const char* key) {
      if (sources[key] != "seed") return;  // the first campaign that measured it
      into = m;
      sources[key] = source;
    };
    switch (f.criterion) {
      case Criterion::pcm: take(t.pcm, "pcm_cell_to_particle"); break;
      case Criterion::domain_resolution: take(t.domain_resolution, "domain_to_cell"); break;
      case Criterion::lower: take(t.lower, "min_cell_to_particle"); break;
    }
  }
  auto out = refmap::thresholds_to_json(t);
  return {{"thresholds", out}, {"sources", sources}};
}

}  // namespace cfddem::findings
