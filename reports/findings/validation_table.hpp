#pragma once
// Validation of the finest grid of a sweep against the experiment in the manner of ASME V&V 20
// (2009): the comparison error E = S - D and the validation uncertainty
// u_val = sqrt(u_num^2 + u_S^2 + u_D^2 [+ u_input^2]), where u_num is the discretisation uncertainty
// (the GCI of the three finest grids, Celik et al. 2008, taken as a 95 % expanded uncertainty: half
// of it), u_S the sampling uncertainty of the simulated statistic, u_D that of the experiment's
// (its trace's sampling error and the digitisation error, 2 % of the pressure axis as
// validation-data/README.md states). u_input (the scatter from uncertain inputs: particle size,
// density, contact parameters, inlet velocity) is not estimated and is said to be missing.
#include <optional>
#include <vector>

#include "reports/document/report.hpp"
#include "reports/results/experiment.hpp"
#include "reports/results/run_metrics.hpp"

namespace cfddem::findings {

// Digitisation error of the traces' pressure axis, relative (validation-data/README.md: 1-2 %).
inline constexpr double kDigitisationError = 0.02;

// None with fewer than one finished run with an SD.
std::optional<document::Table> validation_table(const std::vector<const results::RunMetrics*>& runs,
                                                const results::ExperimentalPressure& experiment);

}  // namespace cfddem::findings
