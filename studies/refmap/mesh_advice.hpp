#pragma once
// Classification of an existing structured mesh on the reference map.
#include <string>
#include <vector>

#include "solver/core/units.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/size_measures.hpp"
#include "studies/refmap/verdict.hpp"

namespace cfddem::refmap {

struct MeshAdvice {
  Dims dims;
  core::Length3 cell;          // dx, dy, dz
  core::Length3 cells_per_axis;  // l_i / d_i (whole numbers for a mesh given by counts)
  double cell_size;            // S_c
  Verdict verdict;
  std::vector<std::string> notes;  // e.g. the domain is not a whole number of cells
};

// Precondition: every cell edge positive and no larger than the domain.
MeshAdvice classify_mesh(const core::Length3& domain, const core::Length3& cell, double particle_diameter, Dims dims,
                         const Thresholds& thresholds = kSeedThresholds);

}  // namespace cfddem::refmap
