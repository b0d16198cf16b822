#include <fmt/format.h>

#include "reports/findings/campaign_findings.hpp"
#include "reports/findings/figure_data.hpp"

namespace cfddem::findings {

// Seed Table 3 (S_d/S_c 15.87, 0.9 m/s): QUICK and MUSCL rows as printed.
CampaignFindings convection_findings(const CampaignContext& c) {
  document::Section s{"Convection scheme (seed Table 3)", {}};
  s.paragraph(c.campaign.description);
  document::Table t{{"scheme", "S_d/S_c", "Theta_max [m2/s2]", "eps 45 mm mean", "eps 45 mm SD", "eps f [Hz]",
                     "p 45 mm mean [Pa]", "p 45 mm SD [Pa]", "p f [Hz]", "p 5 mm mean [Pa]"},
                    {{"seed QUICK", "15.87", "0.0994", "0.5693", "0.1059", "3.13", "283.0", "72.6", "3.13", "544.5 (total drop)"},
                     {"seed MUSCL", "15.87", "0.0997", "0.5668", "0.1040", "3.13", "282.7", "69.8", "3.13", "542.1 (total drop)"}},
                    "Theta_max: the window mean of the largest cell granular temperature. The seed's Delta p is the "
                    "total drop; here the mean pressure 5 mm up (the bed's weight per area is 531 Pa)."};
  for (const auto& r : c.runs) {
    t.rows.push_back({"cfddem " + r.convection, number(r.domain_to_cell, 4), number(r.granular_temperature_max),
                      number(r.voidage_mean, 4), number(r.voidage_sd), number(r.voidage_frequency.value),
                      number(r.pressure_45mm_mean, 4), number(r.pressure_45mm_sd), number(r.pressure_frequency.value),
                      number(r.pressure_5mm_mean, 4)});
  }
  s.table(std::move(t));
  if (c.runs.size() >= 2) {
    const auto& a = c.runs[0];
    const auto& b = c.runs[1];
    s.paragraph(fmt::format("{} against {}: p 45 mm mean differs by {}, its SD by {}, voidage mean by {}.", b.convection,
                            a.convection, percent(b.pressure_45mm_mean / a.pressure_45mm_mean - 1),
                            percent(b.pressure_45mm_sd / a.pressure_45mm_sd - 1), percent(b.voidage_mean / a.voidage_mean - 1)));
  }
  return {{std::move(s)}, {}};
}

}  // namespace cfddem::findings
