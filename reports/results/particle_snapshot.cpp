#include "reports/results/particle_snapshot.hpp"

#include <algorithm>
#include <fstream>
#include <string>

#include "solver/core/input_error.hpp"

namespace cfddem::results {

namespace fs = std::filesystem;

std::vector<SnapshotFile> particle_snapshots(const RunResult& run) {
  std::vector<SnapshotFile> out;
  const fs::path dir = run.folder / "vtk";
  if (run.state != "done" || !fs::is_directory(dir) || !run.scene.is_object()) return out;
  const double every = run.scene.at("output").value("vtk_every", 0.0);
  if (!(every > 0)) return out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("particles_", 0) != 0 || entry.path().extension() != ".vtk") continue;
    try {
      out.push_back({std::stod(name.substr(10)) * every, entry.path()});
    } catch (const std::exception&) {
      continue;  // not one of cfddem's numbered snapshots
    }
  }
  std::sort(out.begin(), out.end(), [](const SnapshotFile& a, const SnapshotFile& b) { return a.time < b.time; });
  return out;
}

std::vector<std::array<double, 3>> read_vtk_points(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file.string(), "", "cannot be opened for reading");
  std::string word;
  while (in >> word && word != "POINTS") {
  }
  std::size_t count = 0;
  std::string type;
  if (!(in >> count >> type)) throw core::InputError(file.string(), "POINTS", "has no point count and type");
  std::vector<std::array<double, 3>> points(count);
  for (auto& p : points) {
    if (!(in >> p[0] >> p[1] >> p[2])) {
      throw core::InputError(file.string(), std::to_string(count), "holds fewer points than its POINTS line says");
    }
  }
  return points;
}

}  // namespace cfddem::results
