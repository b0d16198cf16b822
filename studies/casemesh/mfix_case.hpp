#pragma once
// What cfddem-advise reads of an MFiX project (.mfx or mfix.dat): its background mesh and the
// diameters of its discrete solids. Keywords read (MFiX model/init_namelist.f and
// model/des/des_init_namelist.f): coordinates, x_min/x_max (or xlength), imax, dx, cpx/ncx/erx/
// first_dx/last_dx and the same for y and z, no_k, gravity_x/y/z, mmax, solids_model(m),
// d_p0(m), cgp_stat_wt(m), cartesian_grid.
//
// MFiX's vertical axis is the one gravity points along (y unless gravity_x or gravity_z says
// otherwise); the mesh is returned in cfddem's axes, x across, y the depth, z up, so that a 2-D
// project (no_k) is one cell deep in y as an OpenFOAM pseudo-2-D mesh is.
#include <filesystem>
#include <string>
#include <vector>

#include "studies/casemesh/mfix_keywords.hpp"
#include "studies/casemesh/poly_mesh.hpp"

namespace cfddem::casemesh {

struct MfixSolids {
  int phase;             // m of d_p0(m)
  std::string model;     // DEM or CGP
  double diameter;       // d_p0(m), m
  double parcel;         // the parcel's diameter: d_p0 for DEM, d_p0 cgp_stat_wt^(1/3) for CGP
  std::string where;     // "project.mfx:31 d_p0(1)", for messages
};

struct MfixCase {
  PolyMesh mesh;
  std::string axes;                    // "MFiX x, z, y as x, y, z (gravity along y)"
  std::vector<MfixSolids> solids;      // the discrete phases; empty for a TFM- or PIC-only project
  std::vector<std::string> notes;      // what the advice cannot see (cut cells, other solids models)
};

// The largest mesh read: about 150 bytes a cell as a polyMesh, 750 MB.
inline constexpr double kMaxMfixCells = 5e6;

// Throws core::InputError naming the file, line and keyword for what it cannot read, for a
// cylindrical project (coordinates = 'CYLINDRICAL'), whose cells are not boxes, and for a mesh
// of more than kMaxMfixCells cells.
MfixCase read_mfix_case(const std::filesystem::path& file);
MfixCase mfix_case(const MfixKeywords& keywords);

}  // namespace cfddem::casemesh
