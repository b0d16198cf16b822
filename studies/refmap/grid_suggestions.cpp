#include "studies/refmap/grid_suggestions.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "studies/refmap/domain_advice.hpp"

namespace cfddem::refmap {

namespace {

constexpr int kSamples = 96;  // target sizes tried across the interval

bool admissible(const GridSuggestion& g) { return g.verdict.region == Region::ideal; }

// Every grid near cubic for some target size in [lo, hi]: n_i = round(l_i / S) +- 1.
std::vector<GridSuggestion> candidates(const core::Length3& domain, double d_p, Dims dims, double lo, double hi,
                                       const Thresholds& t) {
  std::set<core::Count3> seen;
  std::vector<GridSuggestion> out;
  for (int s = 0; s < kSamples; ++s) {
    const double size = lo * std::pow(hi / lo, (s + 0.5) / kSamples);
    core::Count3 base{};
    for (int i = 0; i < 3; ++i) base[i] = static_cast<int>(std::lround(domain[i] / size));
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          core::Count3 n{base[0] + dx, dims == Dims::two_d ? 1 : base[1] + dy, base[2] + dz};
          if (n[0] < 1 || n[1] < 1 || n[2] < 1 || n[0] > core::kMaxCellsPerAxis || n[2] > core::kMaxCellsPerAxis ||
              n[1] > core::kMaxCellsPerAxis || !seen.insert(n).second) {
            continue;
          }
          auto g = measure_grid(domain, n, d_p, dims, t);
          if (admissible(g)) out.push_back(std::move(g));
        }
  }
  return out;
}

// Clear of every error band first, then the most nearly cubic, then nearest the centre.
bool better(const GridSuggestion& a, const GridSuggestion& b, double centre) {
  const bool a_near = a.verdict.near_boundary(), b_near = b.verdict.near_boundary();
  if (a_near != b_near) return !a_near;
  if (a.aspect != b.aspect) return a.aspect < b.aspect;
  return std::abs(std::log(a.cell_size) - centre) < std::abs(std::log(b.cell_size) - centre);
}

// From each of `count` log-spaced parts of [lo, hi], the most nearly cubic grid.
std::vector<GridSuggestion> pick(const std::vector<GridSuggestion>& pool, double lo, double hi, int count) {
  std::vector<GridSuggestion> out;
  const double step = std::log(hi / lo) / count;
  for (int k = count - 1; k >= 0; --k) {  // coarse (large S_c) first
    const double a = std::log(lo) + k * step;
    const double centre = a + 0.5 * step;
    const GridSuggestion* best = nullptr;
    for (const auto& g : pool) {
      const double s = std::log(g.cell_size);
      const bool inside = s >= a && (s < a + step || (k == count - 1 && s <= a + step));
      if (!inside) continue;
      if (best == nullptr || better(g, *best, centre)) best = &g;
    }
    if (best != nullptr) out.push_back(*best);
  }
  return out;
}

}  // namespace

GridSuggestion measure_grid(const core::Length3& domain, const core::Count3& cells, double d_p, Dims dims,
                            const Thresholds& t) {
  const core::Length3 cell{domain[0] / cells[0], domain[1] / cells[1], domain[2] / cells[2]};
  const double size = effective_size(cell, dims);
  const MapPoint p{size / d_p, effective_size(domain, dims) / size};
  return {cells, cell, size, aspect_ratio(cell, dims), classify(p, t)};
}

std::vector<GridSuggestion> suggest_grids(const core::Length3& domain, double d_p, Dims dims, int count,
                                          const Thresholds& t) {
  if (count < 1) throw std::invalid_argument("suggest_grids: count must be at least 1");
  const DomainAdvice a = advise_domain(domain, d_p, dims, t);
  if (!a.admissible) return {};
  const double lo = a.cell_size_min.value;
  const double hi = a.cell_size_max.value;
  auto out = pick(candidates(domain, d_p, dims, lo, hi, t), lo, hi, count);
  const auto allows_pcm = [](const GridSuggestion& g) {
    return std::find(g.verdict.methods.begin(), g.verdict.methods.end(), Method::pcm) != g.verdict.methods.end();
  };
  if (a.pcm_admissible && std::none_of(out.begin(), out.end(), allows_pcm)) {
    const double pcm_lo = a.pcm_cell_size_min.value;
    auto pcm = pick(candidates(domain, d_p, dims, pcm_lo, hi, t), pcm_lo, hi, 1);
    if (!pcm.empty()) {
      if (!out.empty()) out.erase(out.begin());
      out.insert(out.begin(), pcm.front());
    }
  }
  return out;
}

}  // namespace cfddem::refmap
