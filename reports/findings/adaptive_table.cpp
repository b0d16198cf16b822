#include "reports/findings/adaptive_table.hpp"

#include <fmt/format.h>

#include "reports/findings/figure_data.hpp"

namespace cfddem::findings {

using nlohmann::json;

namespace {

std::string durations_text(const json& durations) {
  std::string out;
  for (const auto& d : durations) out += (out.empty() ? "" : ", ") + number(d.get<double>());
  return out + " s";
}

// "512 +- 31 Pa (6.1 % <= 10 %)" without the unit: the columns differ.
std::string target_text(const json& t) {
  const double accepted = t.at("accepted_relative_half_width").get<double>();
  if (t.at("value").is_null()) return fmt::format("not estimated (needs {:.3g} %)", 100 * accepted);
  const double relative = t.at("relative_half_width").get<double>();
  return fmt::format("{} +- {} ({:.3g} % {} {:.3g} %)", number(t.at("value").get<double>()),
                     number(t.at("half_width").get<double>()), 100 * relative, relative <= accepted ? "<=" : ">",
                     100 * accepted);
}

}  // namespace

std::optional<document::Table> adaptive_table(const CampaignContext& c) {
  document::Table t{{"run", "ran to", "stopped", "targets (95 % intervals)"}, {}, {}};
  for (const auto& m : c.runs) {
    const json& a = c.run_of(m).adaptive;
    if (!a.is_object()) continue;
    std::string targets;
    for (const auto& target : a.at("targets"))
      targets += (targets.empty() ? "" : "; ") + target.at("target").get<std::string>() + " " + target_text(target);
    t.rows.push_back({"`" + m.id + "`", durations_text(a.at("durations")), a.at("stopped").get<std::string>(), targets});
  }
  if (t.rows.empty()) return std::nullopt;
  t.caption = "Adaptive runs: each went on from its own state until its targets' 95 % intervals were narrow enough, "
              "or to the profile's maximum duration; the durations it ran to, why it stopped, and each target's value "
              "+- half-width (relative half-width against the accepted one).";
  return t;
}

std::string adaptive_cost(const CampaignContext& c) {
  int runs = 0;
  double simulated = 0, at_maximum = 0, wall = 0;
  for (const auto& m : c.runs) {
    const auto& run = c.run_of(m);
    if (!run.adaptive.is_object()) continue;
    ++runs;
    simulated += run.adaptive.at("durations").back().get<double>();
    at_maximum += run.adaptive.at("max_duration").get<double>();
    wall += run.wall_seconds;
  }
  if (runs == 0) return {};
  return fmt::format("{} adaptive runs simulated {} s in all, {:.0f} % of the {} s of every run at its maximum "
                     "duration; {:.3g} h of wall time summed over the runs.",
                     runs, number(simulated), 100 * simulated / at_maximum, number(at_maximum), wall / 3600.0);
}

std::optional<document::Table> refinement_table(const CampaignContext& c, std::string& stopped) {
  const auto& r = c.profile.refinement;
  if (!r.is_object()) return std::nullopt;
  stopped = r.value("stopped", std::string());
  document::Table t{{"round", "runs judged", "bracket (last failing, first passing)", "undecided", "grid target added"},
                    {},
                    fmt::format("The sweep refines `{}` after each pass until the critical ratio is known to +- {:g} or at most "
                                "{} grids are added (README \"Adaptive sweeps\"). It stopped: {}.",
                                r.value("axis", std::string("?")), r.value("half_width", 0.0), r.value("max_added", 0),
                                stopped.empty() ? "not yet" : stopped)};
  int round = 0;
  for (const auto& row : r.value("rounds", nlohmann::json::array())) {
    std::string undecided;
    for (const auto& u : row.value("undecided", nlohmann::json::array()))
      undecided += (undecided.empty() ? "" : ", ") + number(u.get<double>());
    const auto& bracket = row.value("bracket", nlohmann::json());
    t.rows.push_back({std::to_string(++round), std::to_string(row.value("runs", 0)),
                      bracket.is_array() ? fmt::format("{} - {}", number(bracket[0].get<double>()), number(bracket[1].get<double>()))
                                         : "none",
                      undecided.empty() ? "-" : undecided,
                      row.at("added").is_number() ? number(row.at("added").get<double>()) : "-"});
  }
  return t;
}

}  // namespace cfddem::findings
