#pragma once
// The second published bed's measurements: Yue et al. (2020), the time-averaged particle speed across
// the width of a rectangular spouted bed at six heights (validation-data/yue2020/, provenance in its
// README), and the same profile read from a run's probe line (solver/simulation/field_average_output.hpp).
#include <filesystem>
#include <string>
#include <vector>

namespace cfddem::results {

struct SpeedProfile {
  std::string name;          // "h015": H/H0 = 0.15, as the data file and the scene's probe line are named
  double height_ratio = 0;   // H/H0
  std::vector<double> x;     // m from the bed's mid-plane (the slot's axis)
  std::vector<double> speed; // m/s
  // Half-width of each point's 95 % interval, m/s: the run's batch means (line CSV column
  // particle_speed_ci); empty for measurements and for runs that predate the column.
  std::vector<double> half_width;
};

// The static bed height H0 of Yue et al.'s bed, m.
inline constexpr double kYue2020StaticHeight = 0.2;

// The six measured profiles, lowest first. Throws core::InputError naming the file when one is
// missing or malformed.
std::vector<SpeedProfile> read_yue2020_profiles(const std::filesystem::path& validation_data);

// A run's time-averaged particle speed along the probe line `line_<name>.csv` in `run_folder`: the
// magnitude of the solids-volume-weighted mean velocity at each point (PIV's time-averaged vector),
// x from `mid_plane_x`, with its intervals where the file has them. Points no particle ever reached
// (solids fraction 0) are left out. Throws
// core::InputError when the file is missing or lacks its columns.
SpeedProfile read_line_speed(const std::filesystem::path& run_folder, const std::string& name, double mid_plane_x);

}  // namespace cfddem::results
