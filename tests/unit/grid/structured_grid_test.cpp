#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/input_error.hpp"
#include "solver/grid/structured_grid.hpp"

using namespace cfddem::grid;

namespace {
const Box kBed{{0, 0, 0}, {0.090, 0.008, 0.500}};
}

TEST_CASE("geometry of the reference-bed grid", "[grid]") {
  const StructuredGrid g(kBed, {36, 3, 200});
  CHECK(g.cell_count() == 36u * 3u * 200u);
  CHECK(g.spacing(0) == Approx(0.0025));
  CHECK(g.spacing(1) == Approx(0.008 / 3));
  CHECK(g.cell_volume() * static_cast<double>(g.cell_count()) == Approx(kBed.volume()).epsilon(1e-13));
  CHECK(g.effective_cell_size() == Approx(std::cbrt(0.0025 * 0.008 / 3 * 0.0025)));
  CHECK(g.face_area(2) == Approx(0.0025 * 0.008 / 3));
  CHECK(g.face_position(2, 200) == Approx(0.5));
  CHECK(g.cell_centre({0, 0, 0}).isApprox(Vec3(0.00125, 0.008 / 6, 0.00125)));
}

TEST_CASE("linear index and ijk are inverse, x fastest", "[grid]") {
  const StructuredGrid g(kBed, {5, 1, 7});
  for (std::size_t n = 0; n < g.cell_count(); ++n) CHECK(g.linear(g.ijk(n)) == n);
  CHECK(g.linear(1, 0, 0) == 1u);
  CHECK(g.linear(0, 0, 1) == 5u);
}

TEST_CASE("points are located in the closed box, a face belongs to the cell above", "[grid]") {
  const StructuredGrid g(kBed, {9, 1, 50});
  CHECK(g.locate({0.0, 0.0, 0.0}) == Index3{0, 0, 0});
  CHECK(g.locate({0.010, 0.004, 0.010}) == Index3{1, 0, 1});
  CHECK(g.locate({0.090, 0.008, 0.500}) == Index3{8, 0, 49});
  CHECK_FALSE(g.locate({0.0901, 0.004, 0.1}));
  CHECK_FALSE(g.locate({0.01, -1e-9, 0.1}));
}

TEST_CASE("bad grids are rejected naming the field", "[grid][bad-input]") {
  CHECK_THROWS_WITH(StructuredGrid(kBed, {0, 1, 1}), Catch::Matchers::Contains("grid.cells[0]"));
  CHECK_THROWS_WITH(StructuredGrid({{0, 0, 0}, {1, 0, 1}}, {1, 1, 1}), Catch::Matchers::Contains("grid.box.y"));
  CHECK_THROWS_AS(StructuredGrid({{0, 0, 0}, {1, NAN, 1}}, {1, 1, 1}), cfddem::core::InputError);
}
