#pragma once
// The particles a scene starts from: a settled bed file, or a lattice poured at the start.
#include "solver/dem/particles.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::simulation {

// Throws core::InputError naming "scene.particles.initial" when the bed's particles differ
// from the scene's diameter or density (1e-6 relative) or do not fit the domain.
dem::Particles initial_bed(const scene::Scene& scene);

}  // namespace cfddem::simulation
