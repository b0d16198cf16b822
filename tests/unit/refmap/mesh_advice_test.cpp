#include <catch2/catch.hpp>

#include <cmath>

#include "studies/refmap/mesh_advice.hpp"

using namespace cfddem;
using refmap::Dims;

namespace {
const core::Length3 kReferenceBed{0.090, 0.008, 0.500};
constexpr double kDp = 1.545e-3;
}  // namespace

TEST_CASE("a 36x3x200 mesh of the reference bed is ideal, exact method only, near the lower limit", "[refmap][mesh]") {
  const core::Length3 cell{0.090 / 36, 0.008 / 3, 0.500 / 200};
  const auto m = refmap::classify_mesh(kReferenceBed, cell, kDp, Dims::three_d);
  const double sc = std::cbrt(cell[0] * cell[1] * cell[2]);
  CHECK(m.cell_size == Approx(sc));
  CHECK(m.verdict.point.cell_to_particle == Approx(sc / kDp));
  CHECK(m.verdict.point.domain_to_cell == Approx(std::cbrt(0.09 * 0.008 * 0.5) / sc));
  CHECK(m.verdict.region == refmap::Region::ideal);
  CHECK(m.verdict.methods == std::vector<refmap::Method>{refmap::Method::analytical});
  CHECK(m.verdict.margins[0].in_band);  // S_c/d_p = 1.653, within 1.63 +- 0.07
  CHECK(m.notes.empty());
  CHECK(m.cells_per_axis[1] == Approx(3.0));
}

TEST_CASE("the 9x1x50 pseudo-2-D grid reproduces the Table 4 row of Wu et al.", "[refmap][mesh]") {
  const core::Length3 cell{0.010, 0.008, 0.010};
  const auto m = refmap::classify_mesh(kReferenceBed, cell, kDp, Dims::two_d);
  CHECK(m.verdict.point.cell_to_particle == Approx(6.47).margin(0.005));  // Table 4: 6.47
  CHECK(m.verdict.point.domain_to_cell == Approx(21.21).margin(0.005));   // Table 4: 21.21
  CHECK(m.verdict.methods.size() == 2);
}

TEST_CASE("a cell that does not divide the domain is noted, not rejected", "[refmap][mesh]") {
  const auto m = refmap::classify_mesh(kReferenceBed, {0.007, 0.008, 0.010}, kDp, Dims::two_d);
  REQUIRE(m.notes.size() == 1);
  CHECK_THAT(m.notes[0], Catch::Matchers::Contains("along x"));
  CHECK_THROWS_AS(refmap::classify_mesh(kReferenceBed, {0.1, 0.008, 0.01}, kDp, Dims::two_d), std::invalid_argument);
}

TEST_CASE("a fine mesh is questionable because of the lower limit", "[refmap][mesh]") {
  const auto m = refmap::classify_mesh(kReferenceBed, {0.0015, 0.0016, 0.0015}, kDp, Dims::three_d);
  CHECK(m.verdict.region == refmap::Region::questionable);
  REQUIRE(m.verdict.reasons.size() == 1);
  CHECK_THAT(m.verdict.reasons[0], Catch::Matchers::Contains("S_c/d_p"));
  CHECK(m.verdict.margins[0].relative < 0.0);
}
