#pragma once
// The reference map's verdict on a user's own mesh, cell by cell (an OpenFOAM polyMesh or an MFiX
// project's mesh, read by studies/casemesh): each cell's S_c (Eq. 14, of its volume; area-based for a mesh one cell
// deep), S_c/d_p and S_d/S_c, its region and the methods Eq. 19 allows; then the share of cells
// and of volume in each region and the worst cells.
#include <optional>
#include <string>
#include <vector>

#include "solver/core/types.hpp"
#include "solver/core/units.hpp"
#include "studies/casemesh/cell_geometry.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/size_measures.hpp"
#include "studies/refmap/verdict.hpp"

namespace cfddem::advise {

struct CaseRequest {
  std::string source;                 // the case folder or project file, for the report
  double particle_diameter = 0;       // m
  std::string diameter_source;        // "--dp", or the project keyword it came from
  std::string axes;                   // how a project's axes map onto x, y, z (MFiX); "" when as given
  std::vector<std::string> notes;     // what the advice cannot see in the case
  std::optional<refmap::Dims> dims;   // none: 2-D when every cell spans the mesh's depth (y)
  std::optional<core::Length3> domain;  // for S_d; none: the volume-equivalent size of the mesh
  std::optional<double> bed_height;   // only cells whose centroid lies at most this high (z)
};

struct CellVerdict {
  std::size_t cell;
  core::Vec3 centroid;
  double volume, cell_size;  // m^3, S_c
  refmap::Verdict verdict;
};

struct RegionShare {
  std::size_t cells = 0;
  double volume = 0;         // m^3
};

struct CaseAdvice {
  CaseRequest request;
  refmap::Thresholds thresholds;
  std::string thresholds_source;
  std::string format;                    // of the mesh files
  std::size_t mesh_cells = 0;            // all of them; `cells` holds those advised (below the bed height)
  core::Vec3 lower, upper;               // the mesh's bounding box
  refmap::Dims dims;
  std::string dims_reason;
  double domain_size = 0, total_volume = 0;
  std::vector<CellVerdict> cells;
  RegionShare ideal, questionable;
  // Cells failing each criterion (lower_limit, domain_resolution, pcm), and allowing each method.
  std::size_t below_lower_limit = 0, coarser_than_domain_resolution = 0, pcm_not_allowed = 0;
  std::size_t analytical_allowed = 0, pcm_allowed = 0;
  double smallest_ratio = 0, largest_ratio = 0;  // S_c/d_p
  std::vector<std::size_t> worst;  // indices into `cells`: the smallest S_c/d_p first, then the largest S_c
};

CaseAdvice advise_case(const casemesh::PolyMesh& mesh, const casemesh::CellGeometry& geometry, const CaseRequest& request,
                       const refmap::Thresholds& thresholds, const std::string& thresholds_source);

}  // namespace cfddem::advise
