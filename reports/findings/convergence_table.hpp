#pragma once
// The grid convergence index (studies/analysis/grid_convergence.hpp, Celik et al. 2008) of a
// sweep's three finest grids, for the mean pressures, the SD of p 45 mm and its frequency.
#include <optional>
#include <vector>

#include "reports/document/report.hpp"
#include "reports/results/run_metrics.hpp"

namespace cfddem::findings {

// The runs of distinct cell sizes (S_c/d_p: one particle throughout a sweep), finest first.
std::vector<const results::RunMetrics*> distinct_grids(std::vector<const results::RunMetrics*> runs);

// None when the runs have fewer than three distinct cell sizes.
std::optional<document::Table> grid_convergence_table(const std::vector<const results::RunMetrics*>& runs);

}  // namespace cfddem::findings
