#pragma once
// What `cfddem-advise case` reads: the mesh of an OpenFOAM case or an MFiX project, and the
// particle diameter from --dp / --dp-file (d_max of the parcels, as the domain advice reads them)
// or else from the MFiX project (its largest DEM or CGP parcel, times --coarse-grain).
#include <string>
#include <vector>

#include "studies/advise/case_advice.hpp"
#include "studies/casemesh/poly_mesh.hpp"

namespace cfddem::advise {

struct CaseSources {
  std::string openfoam, mfix;  // exactly one
  std::vector<std::string> diameters;
  std::string dp_file;
  double coarse_grain = 1;
};

// Fills the request's source, particle diameter and its source, and for MFiX the axes and notes.
// Throws core::InputError naming the flag or the project keyword.
casemesh::PolyMesh read_case(const CaseSources& sources, CaseRequest& request);

}  // namespace cfddem::advise
