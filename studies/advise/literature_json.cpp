#include "studies/advise/advice_json.hpp"
#include "studies/advise/literature_report.hpp"
#include "studies/refmap/thresholds_file.hpp"

namespace cfddem::advise {

using nlohmann::json;

json literature_json(const literature::LiteratureTable& table, const refmap::LiteratureCheck& check,
                     const refmap::Thresholds& thresholds, const std::string& thresholds_source) {
  json cases = json::array();
  for (const auto& v : check.cases) {
    const auto& c = *v.study;
    json row = verdict_json(v.verdict);
    row["case"] = c.number;
    row["line"] = c.line;
    row["author"] = c.author;
    row["ref"] = c.reference;
    row["dimension"] = literature::to_string(c.dimension);
    row["system"] = literature::to_string(c.system);
    row["d_p"] = c.particle_diameter;
    row["domain_to_particle"] = c.domain_to_particle;
    row["method"] = literature::to_string(c.method);
    row["method_allowed"] = v.method_allowed;
    row["inside_strict"] = v.inside_strict;
    row["inside_seed_precision"] = v.inside_seed_precision;
    row["inside_error_band"] = v.inside_error_band;
    row["note"] = c.note;
    cases.push_back(row);
  }
  json violations = json::array();
  for (const auto& v : table.identity_violations) {
    violations.push_back({{"line", v.line}, {"case", v.number}, {"author", v.author}, {"printed", v.printed},
                          {"product", v.product}, {"deviation", v.deviation}});
  }
  const auto n = check.cases.size();
  return {{"tool", "cfddem-advise literature"},
          {"source", table.source},
          {"thresholds", refmap::thresholds_to_json(thresholds)},
          {"thresholds_source", thresholds_source},
          {"cases", n},
          {"inside_seed_precision", check.inside_seed_precision},
          {"inside_strict", check.inside_strict},
          {"inside_error_band", check.inside_error_band},
          {"near_boundary", check.near_boundary},
          {"percent_inside_seed_precision", check.percent(check.inside_seed_precision)},
          {"percent_inside_strict", check.percent(check.inside_strict)},
          {"percent_inside_error_band", check.percent(check.inside_error_band)},
          {"seed_percent_inside", kSeedPercentInside},
          {"identity_tolerance", literature::kIdentityTolerance},
          {"identity_violations", violations},
          {"verdicts", cases}};
}

}  // namespace cfddem::advise
