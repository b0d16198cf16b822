#include <catch2/catch.hpp>

#include <random>

#include "solver/neighbor/cell_list.hpp"

using cfddem::neighbor::Bounds;
using cfddem::neighbor::CellList;
using cfddem::core::Vec3;

TEST_CASE("cells are no smaller than the interaction range and every particle is binned once") {
  const Bounds box{Vec3::Zero(), Vec3(0.09, 0.008, 0.05)};
  CellList cells(box, 2.045e-3);
  CHECK(cells.counts()[0] == 44);  // floor(90 / 2.045)
  CHECK(cells.counts()[1] == 3);
  CHECK(cells.counts()[2] == 24);
  for (int a = 0; a < 3; ++a) CHECK((box.hi[a] - box.lo[a]) / cells.counts()[a] >= 2.045e-3);

  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(500);
  for (auto& p : x) p = Vec3(0.09 * u(rng), 0.008 * u(rng), 0.05 * u(rng));
  cells.bin(x);
  std::vector<int> seen(x.size(), 0);
  for (int c = 0; c < cells.cell_count(); ++c)
    for (int k = cells.cell_start()[c]; k < cells.cell_start()[c + 1]; ++k) {
      const int i = cells.cell_members()[k];
      ++seen[i];
      CHECK(cells.cell_of(x[i]) == c);
      CHECK(cells.particle_cell()[i] == c);
    }
  for (int s : seen) CHECK(s == 1);
}

TEST_CASE("positions outside the bounds go to the edge cells") {
  CellList cells({Vec3::Zero(), Vec3::Ones()}, 0.25);
  CHECK(cells.cell_of(Vec3(-1.0, -1.0, -1.0)) == 0);
  CHECK(cells.cell_of(Vec3(2.0, 2.0, 2.0)) == cells.cell_count() - 1);
}
