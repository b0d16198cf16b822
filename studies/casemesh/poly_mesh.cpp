#include "studies/casemesh/poly_mesh.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/casemesh/foam_file.hpp"

namespace cfddem::casemesh {

namespace fs = std::filesystem;
using core::InputError;

namespace {
fs::path mesh_folder(const fs::path& case_dir) {
  std::error_code ec;
  if (fs::exists(case_dir / "constant" / "polyMesh", ec)) return case_dir / "constant" / "polyMesh";
  if (fs::exists(case_dir / "owner", ec) || fs::exists(case_dir / "owner.gz", ec)) return case_dir;
  throw InputError("--openfoam", case_dir.string(), "must be an OpenFOAM case (with constant/polyMesh) or a polyMesh folder");
}

void check_consistency(const PolyMesh& m, const fs::path& folder) {
  const auto faces = m.face_offsets.size() - 1;
  const std::string faces_file = (folder / "faces").string();
  if (m.owner.size() != faces)
    throw InputError((folder / "owner").string(), std::to_string(m.owner.size()),
                     fmt::format("owners must be one per face ({} faces)", faces));
  if (m.neighbour.size() > faces)
    throw InputError((folder / "neighbour").string(), std::to_string(m.neighbour.size()),
                     fmt::format("neighbours must be at most one per face ({} faces)", faces));
  for (const auto p : m.face_points)
    if (p >= static_cast<std::int64_t>(m.points.size()))
      throw InputError(faces_file, std::to_string(p), fmt::format("must name one of the {} points", m.points.size()));
  for (std::size_t f = 0; f < m.neighbour.size(); ++f)
    if (m.neighbour[f] >= static_cast<std::int64_t>(m.cell_count) || m.neighbour[f] == m.owner[f])
      throw InputError((folder / "neighbour").string(), fmt::format("face {}: {}", f, m.neighbour[f]),
                       "must be a cell other than the face's owner");
}
}  // namespace

PolyMesh read_poly_mesh(const fs::path& case_dir) {
  const fs::path folder = mesh_folder(case_dir);
  PolyMesh m;
  FoamFile points(folder / "points");
  m.format = "OpenFOAM " + points.header("format") + " polyMesh";
  m.points = points.vectors();
  FoamFile faces(folder / "faces");
  faces.faces(m.face_offsets, m.face_points);
  m.owner = FoamFile(folder / "owner").labels();
  FoamFile neighbour(folder / "neighbour");
  m.neighbour = neighbour.labels();
  if (m.owner.empty()) throw InputError((folder / "owner").string(), "0", "faces make the mesh: it has none");
  m.cell_count = static_cast<std::size_t>(*std::max_element(m.owner.begin(), m.owner.end()) + 1);
  check_consistency(m, folder);
  return m;
}

}  // namespace cfddem::casemesh
