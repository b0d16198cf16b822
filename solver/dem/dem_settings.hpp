#pragma once
// What a DEM scene chooses: time step, gravity, contact law parameters and models, walls, neighbour
// search. Defaults are the reference bed (solver/README.md section 1, seed Table 2).
#include "solver/core/named_choices.hpp"
#include "solver/dem/box_walls.hpp"

namespace cfddem::dem {

enum class TangentialModel { none, viscous, spring_history };

// The scene's names for them (core/named_choices.hpp).
inline constexpr core::ChoiceTable<TangentialModel, 3> kTangentialModels{
    {{"none", TangentialModel::none}, {"viscous", TangentialModel::viscous}, {"spring_history", TangentialModel::spring_history}}};

struct DemSettings {
  Real time_step = 5e-6;
  Vec3 gravity{0.0, 0.0, -9.81};
  Real normal_stiffness = 1e4;        // k_n, N/m, particle-particle and particle-wall
  Real restitution = 0.9;             // particle-particle
  Real wall_restitution = 0.9;        // particle-wall
  Real friction = 0.3;                // particle-particle mu; wall friction is per face in `walls`
  TangentialModel tangential = TangentialModel::spring_history;
  Real tangential_stiffness_ratio = 2.0 / 7.0;  // k_t / k_n for spring_history
  Real rolling_friction = 0.0;        // mu_r of seed Appendix B; 0 turns rolling resistance off
  BoxWalls walls;
  Real skin = 0.5e-3;                 // Verlet skin, m (LIGGGHTS anchor: 0.5 mm = 0.32 d)
  // The near list's skin, m (dem_engine.hpp): the listed pairs the force loop screens between two of
  // its builds are those within near_skin of touching. Changes which pairs are screened, never which
  // touch: the results are the same bytes for any value in (0, skin].
  Real near_skin = 0.05e-3;
  int sort_every_builds = 10;         // reorder particles by cell every so many list builds (0: never)
  Real overlap_tolerance = 0.05;      // largest initial overlap, as a fraction of the smaller radius
  Real max_step_fraction = 0.2;       // largest dt as a fraction of the shortest collision time
};

}  // namespace cfddem::dem
