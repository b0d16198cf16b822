#pragma once
// Particle positions a run wrote as legacy VTK (cfddem run's vtk/particles_NNNNNN.vtk, written
// every output.vtk_every seconds), for the report's snapshots of the bed (seed Figs. 6, 9).
#include <array>
#include <filesystem>
#include <vector>

#include "reports/results/campaign_results.hpp"

namespace cfddem::results {

struct SnapshotFile {
  double time;  // s: index times the scene's output.vtk_every
  std::filesystem::path file;
};

// The run's particle snapshots in time order; empty when it wrote none.
std::vector<SnapshotFile> particle_snapshots(const RunResult& run);

// The POINTS of an ASCII legacy VTK file. Throws core::InputError naming the file when malformed.
std::vector<std::array<double, 3>> read_vtk_points(const std::filesystem::path& file);

}  // namespace cfddem::results
