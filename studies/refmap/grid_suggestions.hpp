#pragma once
// Concrete structured grids (nx, ny, nz) whose cells land in the white region of the
// reference map for a given domain and particle size.
#include <vector>

#include "solver/core/units.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/size_measures.hpp"
#include "studies/refmap/verdict.hpp"

namespace cfddem::refmap {

struct GridSuggestion {
  core::Count3 cells;
  core::Length3 cell;   // dx, dy, dz
  double cell_size;     // S_c by `dims`
  double aspect;        // aspect_ratio(cell, dims)
  Verdict verdict;
  long total_cells() const { return static_cast<long>(cells[0]) * cells[1] * cells[2]; }
};

// The grid of `cells` over `domain`, measured and classified.
GridSuggestion measure_grid(const core::Length3& domain, const core::Count3& cells, double particle_diameter,
                            Dims dims, const Thresholds& thresholds = kSeedThresholds);

// Up to `count` admissible grids from coarse to fine. The admissible S_c interval is
// split into `count` equal parts on a log scale; from each part comes the grid whose
// verdict is clear of every error band (if any is), with the most nearly cubic cells
// (ties: the one nearest the part's centre). In 2-D the grid has
// one cell in depth (ny = 1), as the pseudo-2-D cases of the seed's Table 4. When PCM is
// admissible somewhere but no chosen grid allows it, the coarsest part is redrawn inside
// the PCM range so the advice always shows one PCM grid.
std::vector<GridSuggestion> suggest_grids(const core::Length3& domain, double particle_diameter, Dims dims,
                                          int count, const Thresholds& thresholds = kSeedThresholds);

}  // namespace cfddem::refmap
