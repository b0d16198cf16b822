// The field types the solver interpolates and deposits: scalars (eps, p) and vectors (u).
#include "solver/interpolation/deposition.hpp"
#include "solver/interpolation/point_interpolation.hpp"

namespace cfddem::interpolation {

template void interpolate<Real>(const Scheme&, const grid::StructuredGrid&, const std::vector<Real>&,
                                const std::vector<Vec3>&, std::vector<Real>&);
template void interpolate<Vec3>(const Scheme&, const grid::StructuredGrid&, const std::vector<Vec3>&,
                                const std::vector<Vec3>&, std::vector<Vec3>&);
template void deposit<Real>(const void_fraction::CellWeights&, const std::vector<Real>&, Share, std::vector<Real>&);
template void deposit<Vec3>(const void_fraction::CellWeights&, const std::vector<Vec3>&, Share, std::vector<Vec3>&);

}  // namespace cfddem::interpolation
