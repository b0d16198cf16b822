#pragma once
// A box of hexahedra given by the node coordinates along each axis, as a polyMesh (faces of four
// points ordered so that the right-hand normal points from owner to neighbour, and out of the mesh
// on the boundary; internal faces first), so that a structured mesh from another code is read by
// the same cell geometry, advice and VTU writer as an OpenFOAM one.
#include <array>
#include <string>
#include <vector>

#include "studies/casemesh/poly_mesh.hpp"

namespace cfddem::casemesh {

// nodes[a]: increasing coordinates along axis a (at least two). Cell (i, j, k) is cell
// i + n_x (j + n_y k).
PolyMesh structured_mesh(const std::array<std::vector<double>, 3>& nodes, std::string format);

}  // namespace cfddem::casemesh
