#pragma once
// Relations between scene sections that no single section can check: sizes against each other,
// the DEM step against the collision time, the grid and the run length against what one run can
// hold, the boundary conditions against gravity. Each throws core::InputError naming
// the scene key, the value and the rule (README "cfddem run and scenes").
#include "solver/scene/scene.hpp"

namespace cfddem::scene {

inline constexpr double kMaxFluidSteps = 1e9;     // fluid steps of one run
inline constexpr double kMaxParticleBoxes = 1e8;  // domain volume over d_p^3 (the reference bed: 1e5)

void check_consistency(const Scene& s);

}  // namespace cfddem::scene
