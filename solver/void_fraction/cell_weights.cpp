#include "solver/void_fraction/cell_weights.hpp"

namespace cfddem::void_fraction {

void CellWeights::clear() {
  offsets.assign(1, 0);
  cells.clear();
  volumes.clear();
  particle_volumes.clear();
  outside_volumes.clear();
}

}  // namespace cfddem::void_fraction
