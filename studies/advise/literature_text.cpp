#include <fmt/format.h>

#include "studies/advise/advice_text.hpp"
#include "studies/advise/literature_report.hpp"

namespace cfddem::advise {

namespace {

std::string verdict_cell(const refmap::CaseVerdict& v) {
  if (v.inside_strict) return v.verdict.near_boundary() ? "ideal (in an error band)" : "ideal";
  std::string s = v.inside_seed_precision ? "ideal at 2 decimals; strictly questionable" : "questionable";
  for (const auto& m : v.verdict.margins) {
    if (!m.satisfied && m.name != "pcm") s += fmt::format(": {} {:.3g} < {}", m.quantity, m.value, m.threshold);
  }
  return s;
}

void identity_section(std::string& out, const literature::LiteratureTable& table) {
  out += fmt::format("\nIdentity S_d/d_p = (S_d/S_c)(S_c/d_p) within {:.0f} %: ", literature::kIdentityTolerance * 100);
  if (table.identity_violations.empty()) {
    out += "every row holds\n";
    return;
  }
  out += fmt::format("{} row(s) break it (kept as printed)\n", table.identity_violations.size());
  for (const auto& v : table.identity_violations) {
    out += fmt::format("  line {} (case {}, {}): S_d/d_p printed {:.2f}, (S_d/S_c)(S_c/d_p) = {:.2f} ({:+.1f} %)\n",
                       v.line, v.number, v.author, v.printed, v.product, v.deviation * 100.0);
  }
}

}  // namespace

std::string literature_text(const literature::LiteratureTable& table, const refmap::LiteratureCheck& check,
                            const refmap::Thresholds& thresholds, const std::string& thresholds_source) {
  const int n = static_cast<int>(check.cases.size());
  std::string out = fmt::format("Literature cases of the seed's Table 4 on the reference map ({} cases, {})\n", n,
                                table.source);
  out += criteria_line(thresholds, thresholds_source);
  out += fmt::format("{:>3}  {:<22} {:>3}  {:<8} {:<3} {:>7} {:>7} {:>7}  {:<10}  {}\n", "#", "author", "ref", "dim",
                     "sys", "d_p(mm)", "S_c/d_p", "S_d/S_c", "method", "verdict");
  for (const auto& v : check.cases) {
    const auto& c = *v.study;
    out += fmt::format("{:>3}  {:<22} {:>3}  {:<8} {:<3} {:>7.4g} {:>7.3f} {:>7.2f}  {:<10}  {}{}\n", c.number,
                       c.author, c.reference, literature::to_string(c.dimension), literature::to_string(c.system),
                       c.particle_diameter * 1e3, c.cell_to_particle, c.domain_to_cell,
                       literature::to_string(c.method), verdict_cell(v),
                       v.method_allowed ? "" : "; method not allowed by Eq. 19");
  }
  identity_section(out, table);
  out += "\nInside the ideal (white) region:\n";
  out += fmt::format("  at the seed's two-decimal precision: {:>2} of {} = {:.1f} % (seed: {:.1f} %)\n",
                     check.inside_seed_precision, n, check.percent(check.inside_seed_precision), kSeedPercentInside);
  out += fmt::format("  strictly, at the printed values:     {:>2} of {} = {:.1f} %\n", check.inside_strict, n,
                     check.percent(check.inside_strict));
  out += fmt::format("  within the error bands:              {:>2} of {} = {:.1f} %\n", check.inside_error_band, n,
                     check.percent(check.inside_error_band));
  out += fmt::format("  cases inside an error band (verdict uncertain): {}\n", check.near_boundary);
  int disallowed = 0;
  for (const auto& v : check.cases) disallowed += !v.method_allowed;
  out += fmt::format("Cases that used a method Eq. 19 does not allow there: {}\n", disallowed);
  return out;
}

}  // namespace cfddem::advise
