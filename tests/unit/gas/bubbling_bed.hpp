#pragma once
// A gas test's stand-in for a bubbling bed: eps of a packed layer below 0.1 m with a rising void
// (a bubble) whose centre moves with the step, on a grid 0.064 x 0.004 x 0.14 m.
#include <cmath>
#include <vector>

#include "solver/grid/structured_grid.hpp"

namespace cfddem::gas::testing {

inline std::vector<double> bubbling_bed(const grid::StructuredGrid& grid, int step) {
  constexpr double kPi = 3.14159265358979323846;
  std::vector<double> eps(grid.cell_count());
  for (std::size_t n = 0; n < eps.size(); ++n) {
    const Vec3 x = grid.cell_centre(grid.ijk(n));
    const double r = std::hypot(x[0] - 0.03 - 0.002 * step, x[2] - 0.05 - 0.004 * step);
    const double bed = x[2] < 0.1 ? 0.45 + 0.05 * std::sin(2 * kPi * x[0] / 0.064) : 1.0;
    eps[n] = r < 0.015 ? 0.95 : bed;
  }
  return eps;
}

}  // namespace cfddem::gas::testing
