#include "studies/campaign/sweep_refinement.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::campaign {

using nlohmann::json;

namespace {

// Targets scanned per bracket: grids of one axis differ by a cell in one direction, a few per cent
// in ratio at most, so a scan this fine meets every grid of the bracket.
constexpr int kScanSteps = 400;

double ratio_of(const GridChoice& g, AxisKind kind) {
  return kind == AxisKind::domain_to_cell ? g.domain_to_cell : g.cell_to_particle;
}

}  // namespace

std::optional<GridCandidate> grid_between(const json& scene, AxisKind kind, double low, double high,
                                          const std::vector<std::array<int, 3>>& taken) {
  std::optional<GridCandidate> best;
  const double middle = 0.5 * (low + high);
  for (int i = 1; i < kScanSteps; ++i) {
    const double target = low + (high - low) * i / kScanSteps;
    GridChoice g{};
    try {
      g = grid_for_target(scene, kind, target, "refine");
    } catch (const core::InputError&) {
      continue;  // no grid near this target
    }
    const double r = ratio_of(g, kind);
    if (!(r > low && r < high)) continue;
    if (std::find(taken.begin(), taken.end(), g.cells) != taken.end()) continue;
    if (best && best->grid.cells == g.cells) {
      if (std::abs(target - r) < std::abs(best->target - r)) best->target = target;
      continue;
    }
    if (!best || std::abs(r - middle) < std::abs(ratio_of(best->grid, kind) - middle)) best = GridCandidate{target, g};
  }
  return best;
}

RefinementStep next_refinement(const analysis::CriticalRatio& found, const std::vector<double>& points,
                               const RefineSettings& s, std::size_t added,
                               const std::function<std::optional<double>(double, double)>& between) {
  if (!found.found) return {std::nullopt, "no bracket to refine: " + found.note};
  if (found.uncertainty <= s.half_width)
    return {std::nullopt, fmt::format("bracket narrow enough: {:.4g} +- {:.2g} (target +- {:g})", found.value,
                                      found.uncertainty, s.half_width)};
  if (added >= s.max_added) return {std::nullopt, fmt::format("max_added ({}) points added", s.max_added)};
  std::vector<double> inside{found.last_failing, found.first_passing};
  for (double p : points)
    if (p > found.last_failing && p < found.first_passing) inside.push_back(p);
  std::sort(inside.begin(), inside.end());
  inside.erase(std::unique(inside.begin(), inside.end()), inside.end());
  // Widest gap first; a gap without a realisable grid gives way to the next.
  std::vector<std::pair<double, double>> gaps;
  for (std::size_t i = 0; i + 1 < inside.size(); ++i) gaps.emplace_back(inside[i], inside[i + 1]);
  std::stable_sort(gaps.begin(), gaps.end(),
                   [](const auto& a, const auto& b) { return a.second - a.first > b.second - b.first; });
  for (const auto& [low, high] : gaps) {
    if (const auto target = between(low, high)) return {*target, ""};
  }
  return {std::nullopt, fmt::format("no realisable grid lies between {:.4g} and {:.4g} that the sweep lacks",
                                    found.last_failing, found.first_passing)};
}

double short_target(const json& scene, AxisKind kind, const GridCandidate& candidate) {
  const double rounded = std::stod(fmt::format("{:.4g}", candidate.target));
  return grid_for_target(scene, kind, rounded, "refine").cells == candidate.grid.cells ? rounded : candidate.target;
}

}  // namespace cfddem::campaign
