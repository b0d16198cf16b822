#include "reports/app/report_builder.hpp"

#include <algorithm>
#include <ctime>
#include <map>
#include <set>

#include <fmt/format.h>

#include "reports/app/provenance.hpp"
#include "reports/findings/literature_findings.hpp"
#include "reports/findings/runs_table.hpp"
#include "solver/core/input_error.hpp"
#include "studies/refmap/thresholds_file.hpp"

namespace cfddem::report_app {

namespace {

using findings::CriticalFinding;
using nlohmann::json;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M UTC", &tm);
  return text;
}

std::string undecided_text(const analysis::CriticalRatio& m) {
  if (m.undecided.empty()) return "";
  std::string out = "; undecided at";
  for (const double r : m.undecided) out += fmt::format(" {:.3g}", r);
  return out;
}

std::string measured_text(const analysis::CriticalRatio& m) {
  if (!m.found) return "not bracketed: " + m.note + undecided_text(m);
  return fmt::format("{:.2f} +- {:.2f} (between {:.3g} and {:.3g}){}{}", m.value, m.uncertainty, m.last_failing,
                     m.first_passing, undecided_text(m), m.note.empty() ? "" : "; " + m.note);
}

document::Section critical_section(const std::vector<CriticalFinding>& found) {
  document::Section s{"Measured critical ratios against the seed", {}};
  s.paragraph("Each critical ratio is the midpoint of the last failing and the first passing sweep point above which "
              "every point passes, with half their distance as its uncertainty, as the seed quotes its own "
              "(3.82 +- 0.02, 19.3 +- 0.92, 1.63 +- 0.07). A point passes when the 95 % interval of what it is judged by "
              "lies inside the acceptance band, fails when the interval lies outside it, and is undecided otherwise "
              "(an equivalence test); undecided points widen the bracket and are listed.");
  if (std::any_of(found.begin(), found.end(), [](const CriticalFinding& f) { return f.profile == "quick"; }))
    s.paragraph("Quick profiles simulate well under the seed's 10 s and sweep a few points: their brackets are wide "
                "and their start-up windows are not the seed's statistical steady state.");
  document::Table t{{"criterion", "seed", "measured", "campaign (profile)", "rule"}, {}, ""};
  for (const auto& f : found) {
    const auto seed = findings::seed_value(f.criterion);
    t.rows.push_back({f.label, fmt::format("{:g} +- {:g}", seed.value, seed.band), measured_text(f.measured),
                      fmt::format("{} ({})", f.campaign, f.profile), f.rule});
  }
  if (t.rows.empty()) s.paragraph("No campaign of a study kind that measures a critical ratio was found.");
  else s.table(std::move(t));
  return s;
}

json finding_json(const CriticalFinding& f) {
  const auto seed = findings::seed_value(f.criterion);
  json j{{"criterion", findings::criterion_name(f.criterion)}, {"label", f.label}, {"campaign", f.campaign},
         {"profile", f.profile}, {"seed", {{"value", seed.value}, {"band", seed.band}}}, {"found", f.measured.found},
         {"rule", f.rule}};
  if (f.measured.found) {
    j["measured"] = {{"value", f.measured.value}, {"uncertainty", f.measured.uncertainty},
                     {"last_failing", f.measured.last_failing}, {"first_passing", f.measured.first_passing}};
  }
  if (!f.measured.note.empty()) j["note"] = f.measured.note;
  return j;
}

// Finished runs' figures; a run whose files cannot be read is reported, not fatal.
// "d4a8e780363e" or "d4a8e780363e, not recorded" for the runs of one profile.
std::string commits_of(const std::vector<results::RunMetrics>& runs) {
  std::set<std::string> commits;
  for (const auto& r : runs) commits.insert(r.commit);
  std::string out;
  for (const auto& c : commits) out += (out.empty() ? "" : ", ") + c;
  return out.empty() ? "no finished runs" : out;
}


}  // namespace

BuiltReport build_report(const std::filesystem::path& dir, const std::string& profile,
                         const std::filesystem::path& figure_folder) {
  const auto campaigns = results::read_results(dir);
  std::optional<results::ExperimentalPressure> experiment;
  std::string experiment_note;
  try {
    experiment = results::read_experimental_pressure();
    experiment_note = fmt::format("van Wachem et al. (2001), digitised, treated as 0.9 m/s (`validation-data/`): "
                                  "SD {:.1f} +- {:.1f} Pa, {:.2f} +- {:.2f} Hz (95 %)", experiment->sd_estimate.value,
                                  experiment->sd_estimate.half_width(), experiment->frequency_estimate.value,
                                  experiment->frequency_estimate.half_width());
  } catch (const core::InputError& e) {
    experiment_note = std::string("not available: ") + e.what();
  }
  BuiltReport b;
  b.report.title = "cfddem validation report";
  std::vector<document::Section> body;
  std::vector<results::RunMetrics> all_runs;
  json campaign_list = json::array();
  std::vector<std::string> unreadable;
  std::map<std::pair<std::string, std::string>, int> named_alike;  // (campaign, profile): how many folders
  for (const auto& c : campaigns)
    for (const auto& p : c.profiles) ++named_alike[{c.name, p.name}];
  for (const auto& c : campaigns) {
    for (const auto& p : c.profiles) {
      if (!profile.empty() && p.name != profile) continue;
      const bool shared = named_alike[{c.name, p.name}] > 1;
      findings::CampaignContext context{c, p, results::finished_metrics(p, &unreadable), figure_folder,
                                        experiment ? &*experiment : nullptr,
                                        shared ? c.folder.filename().string() : std::string()};
      auto f = findings::campaign_findings(context);
      for (auto& s : f.sections) body.push_back(std::move(s));
      b.critical.insert(b.critical.end(), f.critical.begin(), f.critical.end());
      all_runs.insert(all_runs.end(), context.runs.begin(), context.runs.end());
      b.report.facts.emplace_back(shared ? fmt::format("campaign {} (`{}`)", c.name, c.folder.filename().string())
                                         : fmt::format("campaign {}", c.name),
                                  fmt::format("profile `{}`, {}; {} done, {} failed, {} pending; solver commit {}",
                                              p.name, findings::runs_window(context), p.count("done"),
                                              p.count("failed"), p.count("pending"),
                                              commits_of(context.runs)));
      campaign_list.push_back({{"name", c.name}, {"study", c.study}, {"profile", p.name}, {"duration", p.duration},
                               {"done", p.count("done")}, {"failed", p.count("failed")}, {"pending", p.count("pending")}});
    }
  }
  if (campaign_list.empty()) throw core::InputError("--profile", profile, "matches no profile of the campaigns in DIR");
  b.thresholds = findings::measured_thresholds(b.critical);
  b.report.facts.emplace_back("results", "`" + dir.string() + "`");
  b.report.facts.emplace_back("report commit", source_commit());
  b.report.facts.emplace_back("machine", machine_description());
  b.report.facts.emplace_back("generated", utc_now());
  b.report.facts.emplace_back("experiment", experiment_note);
  b.report.sections.push_back(critical_section(b.critical));
  for (auto& s : body) b.report.sections.push_back(std::move(s));
  const auto measured = refmap::thresholds_from_json(b.thresholds.at("thresholds"), "measured thresholds");
  b.report.sections.push_back(findings::literature_section(all_runs, measured, figure_folder));
  if (!unreadable.empty()) {
    document::Section s{"Runs that could not be read", {}};
    for (const auto& u : unreadable) s.paragraph(u);
    b.report.sections.push_back(std::move(s));
  }
  json critical = json::array();
  for (const auto& f : b.critical) critical.push_back(finding_json(f));
  b.summary = {{"campaigns", campaign_list}, {"critical_ratios", critical}, {"thresholds", b.thresholds}};
  return b;
}

}  // namespace cfddem::report_app
