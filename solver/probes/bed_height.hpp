#pragma once
// Bed height from particle positions: the height above the floor below which a fraction q
// of the particle centres lie (q = 0.95 by default, robust to the few particles a bursting
// bubble throws up), plus one radius so a packed layer reads its top surface.
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::probes {

core::Real bed_height(const std::vector<core::Vec3>& positions, core::Real radius, core::Real floor_z,
                      core::Real quantile = 0.95);

}  // namespace cfddem::probes
