#pragma once
// Satellite ("divided") method: the particle is split into 29 sub-volumes of equal
// volume V_p/29 and each goes to the cell holding its representative point, as in the
// divided void fraction of CFDEMcoupling. Layout (documented choice): a central ball of
// radius R1 = (1/29)^(1/3) r and two shells [R1, R2], [R2, r] with R2 = (15/29)^(1/3) r,
// each shell split into 14 pieces represented by points in the 6 axis and 8 cube-diagonal
// directions, at the shell's volume-median radius ((Ri^3 + Ro^3)/2)^(1/3). Points outside
// the box carry their volume outside the domain.
#include <array>

#include "solver/void_fraction/cell_locator.hpp"
#include "solver/void_fraction/weight_buffer.hpp"

namespace cfddem::void_fraction {

struct Satellite {
  static constexpr const char* name = "satellite";
  static constexpr int kPieces = 29;

  // Unit-radius offsets of the 29 representative points.
  static const std::array<core::Vec3, kPieces>& layout();

  void map(const CellLocator& at, const core::Vec3& centre, core::Real radius, WeightBuffer& out) const;
};

}  // namespace cfddem::void_fraction
