#include "reports/findings/validation_table.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "reports/findings/convergence_table.hpp"
#include "reports/findings/figure_data.hpp"
#include "studies/analysis/grid_convergence.hpp"

namespace cfddem::findings {

namespace {

// The three finest grids' SD: the GCI's discretisation uncertainty of the finest, as a standard
// uncertainty (half the 95 % GCI band); NaN when there are fewer grids, they do not converge or
// their differences lie within the sampling noise (which u_S already counts).
double numerical_uncertainty(const std::vector<const results::RunMetrics*>& runs) {
  const auto grids = distinct_grids(runs);
  if (grids.size() < 3) return std::nan("");
  const auto at = [&](int i) {
    return analysis::GridValue{grids[i]->cell_to_particle, grids[i]->pressure_45mm_sd,
                               grids[i]->pressure_45mm_sd_half_width};
  };
  const auto g = analysis::grid_convergence(at(0), at(1), at(2));
  return g.gci_fine * std::abs(grids[0]->pressure_45mm_sd) / 2;
}

}  // namespace

std::optional<document::Table> validation_table(const std::vector<const results::RunMetrics*>& runs,
                                                const results::ExperimentalPressure& e) {
  std::vector<const results::RunMetrics*> with_sd;
  for (const auto* r : runs)
    if (std::isfinite(r->pressure_45mm_sd)) with_sd.push_back(r);
  const auto by_size = distinct_grids(with_sd);
  if (by_size.empty()) return std::nullopt;
  const auto& fine = *by_size.front();
  const double S = fine.pressure_45mm_sd, D = e.sd, E = S - D;
  const double u_num = numerical_uncertainty(by_size);
  const double u_S = fine.pressure_45mm_sd_standard_error;
  const double u_D = std::hypot(e.sd_standard_error, kDigitisationError * D);
  const bool with_num = std::isfinite(u_num);
  const double u_val = std::sqrt((with_num ? u_num * u_num : 0.0) + (std::isfinite(u_S) ? u_S * u_S : 0.0) + u_D * u_D);
  const std::string verdict = std::abs(E) <= 2 * u_val
                                  ? "|E| within 2 u_val: no model error shows at this precision"
                                  : "|E| beyond 2 u_val: a model error of about E +- 2 u_val";
  document::Table t{{"quantity", "S (finest grid)", "D (experiment)", "E = S - D", "u_num", "u_S", "u_D", "u_input",
                     "u_val", "verdict"},
                    {{"SD p 45 mm [Pa]", number(S), number(D), number(E),
                      with_num ? number(u_num, 2) : "n/a (no grid convergence resolved)", number(u_S, 2), number(u_D, 2),
                      "not estimated", number(u_val, 2) + (with_num ? "" : " (without u_num)"), verdict}},
                    fmt::format("Validation in the manner of ASME V&V 20: S on the finest grid (S_c/d_p {}); u_num "
                                "half the GCI of the three finest grids; u_S and u_D sampling standard errors "
                                "(autocorrelation-corrected), u_D with {} % digitisation error; u_input (particle, "
                                "contact and inlet scatter) not estimated, so u_val is a lower bound.",
                                number(fine.cell_to_particle), 100 * kDigitisationError)};
  return t;
}

}  // namespace cfddem::findings
