#pragma once
// Where a campaign reads and writes the scene (the scene format of `cfddem run`, README
// "Scenes"): the only scene keys the study runner knows by name.
namespace cfddem::campaign::scene_paths {

inline constexpr const char* kDomainSize = "/domain/size";            // [l_x, l_y, l_z], m
inline constexpr const char* kParticleDiameter = "/particles/diameter";  // m
inline constexpr const char* kGridCells = "/grid/cells";              // [n_x, n_y, n_z]
inline constexpr const char* kDuration = "/time/duration";            // s
inline constexpr const char* kStatisticsWindow = "/statistics/window";  // [begin, end], s

}  // namespace cfddem::campaign::scene_paths
