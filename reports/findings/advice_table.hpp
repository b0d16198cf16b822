#pragma once
// The advice `cfddem-advise --domain --dp` gives for each bed the campaigns ran (studies/refmap/
// domain_advice.hpp, seed Eqs. 18-19), under the seed's criteria and under the measured ones side by
// side: the admissible cell sizes and where PCM may be used.
#include <optional>
#include <vector>

#include "reports/document/report.hpp"
#include "reports/results/run_metrics.hpp"
#include "studies/refmap/criteria.hpp"

namespace cfddem::findings {

// One row per bed (domain and d_p), size measure (volume-based and, for a bed meshed one cell deep
// somewhere in the runs, also area-based) and set of criteria; none when no run names its bed.
std::optional<document::Table> advice_table(const std::vector<results::RunMetrics>& runs,
                                            const refmap::Thresholds& measured);

}  // namespace cfddem::findings
