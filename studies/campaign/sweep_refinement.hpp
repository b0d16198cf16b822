#pragma once
// An adaptive sweep (README "Campaigns"): a profile's "refine": {"axis": "ratio", "half_width": 0.1,
// "max_added": 4} adds realisable grid points to a grid axis after each pass, between the last
// failing point and the first of the passing tail (studies/analysis/critical_ratio.hpp), until the
// critical ratio's uncertainty is at most half_width, no realisable grid lies inside the bracket, or
// max_added points were added. Each new point bisects the widest gap between the sweep's points
// inside the bracket, so undecided points narrow it too.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/analysis/critical_ratio.hpp"
#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/grid_target.hpp"

namespace cfddem::campaign {

// A grid and a target that picks it (grid_target.hpp chooses among a few grids near each target, so
// a grid's own ratio need not pick it).
struct GridCandidate {
  double target;
  GridChoice grid;
};

// The grid some target picks whose ratio lies strictly inside (low, high) and whose cells no grid of
// `taken` has, nearest the midpoint, with the target nearest its ratio that picks it; none when every
// grid in between is taken.
std::optional<GridCandidate> grid_between(const nlohmann::json& scene, AxisKind kind, double low, double high,
                                       const std::vector<std::array<int, 3>>& taken);

struct RefinementStep {
  std::optional<double> target;  // the next grid target of the axis; none: refinement stops
  std::string stopped;           // why it stops (empty while it goes on)
};

// `points` are the sweep's ratios (any order, repeats allowed), `found` their critical ratio;
// `between(low, high)` gives the target of a realisable grid to add between two of them, if any.
RefinementStep next_refinement(const analysis::CriticalRatio& found, const std::vector<double>& points,
                               const RefineSettings& settings, std::size_t added,
                               const std::function<std::optional<double>(double, double)>& between);

// The candidate's target to 4 significant digits, short enough to read in a run id, where that still
// picks the same grid; the full target otherwise.
double short_target(const nlohmann::json& scene, AxisKind kind, const GridCandidate& candidate);

}  // namespace cfddem::campaign
