// The seed's Eq. 14 sizes and the rule between them, on the reference bed (90 x 8 x 500 mm,
// d_p = 1.545 mm) whose figures the seed prints.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/core/size_measure.hpp"

using namespace cfddem::core;

namespace {
const Length3 kDomain{0.09, 0.008, 0.5};
constexpr double kDp = 1.545e-3;
}  // namespace

TEST_CASE("the reference bed's sizes: S_d 71.14 mm volume based, 212.1 mm area based", "[core][sizes]") {
  CHECK(effective_size(kDomain, SizeDims::three_d) * 1e3 == Approx(71.14).epsilon(1e-4));
  CHECK(effective_size(kDomain, SizeDims::two_d) * 1e3 == Approx(212.13).epsilon(1e-4));
  // The reference grid: S_c/d_p = 2.38 (seed Figs. 2-3), two cells in depth.
  const auto r = size_ratios(kDomain, {26, 2, 140}, kDp, mesh_size_dims({26, 2, 140}));
  CHECK(mesh_size_dims({26, 2, 140}) == SizeDims::three_d);
  CHECK(r.cell_to_particle == Approx(2.38).epsilon(2e-3));
  CHECK(r.domain_to_cell == Approx(71.14 / (2.38 * 1.545)).epsilon(3e-3));
}

TEST_CASE("one mesh: area based exactly when one cell spans the depth", "[core][sizes]") {
  CHECK(mesh_size_dims({7, 1, 36}) == SizeDims::two_d);
  CHECK(mesh_size_dims({7, 2, 36}) == SizeDims::three_d);
  CHECK(mesh_size_dims({1, 1, 1}) == SizeDims::two_d);
  // 7 x 1 x 36 by hand: cells 12.857 x 8 x 13.889 mm; area based sqrt(12.857 x 13.889) = 13.363 mm.
  const auto area = size_ratios(kDomain, {7, 1, 36}, kDp, SizeDims::two_d);
  CHECK(area.cell_to_particle == Approx(13.363 / 1.545).epsilon(1e-4));
  CHECK(area.domain_to_cell == Approx(212.13 / 13.363).epsilon(1e-4));
  CHECK(mesh_size_dims_reason(SizeDims::two_d).find("one cell spans the depth") != std::string_view::npos);
}

TEST_CASE("one sweep, one measure: the seed's coarsest reference grid is the same cell in Figs. 4 and 8",
          "[core][sizes]") {
  // S_c/d_p = 7.41 (Fig. 4) and S_d/S_c = 6.2 (Fig. 8) both describe S_c = 11.45 mm volume based.
  const double s_c = 7.41 * kDp;
  CHECK(effective_size(kDomain, SizeDims::three_d) / s_c == Approx(6.2).epsilon(0.01));
  CHECK(effective_size(kDomain, SizeDims::two_d) / s_c == Approx(18.5).epsilon(0.01));  // not the 6.2 printed
  // Such a cell is one cell deep in the 8 mm bed, yet the sweep holds deeper grids: volume based.
  CHECK(sweep_size_dims({{7, 1, 36}, {26, 2, 140}, {41, 4, 225}}) == SizeDims::three_d);
  CHECK(sweep_size_dims({{7, 1, 36}, {18, 1, 100}}) == SizeDims::two_d);
  // The grid our campaign picks for 6.2 (studies/campaigns/03_domain_resolution.json) reads 6.31 so.
  const auto r = size_ratios(kDomain, {7, 1, 36}, kDp, SizeDims::three_d);
  CHECK(r.domain_to_cell == Approx(6.31).epsilon(2e-3));
  CHECK(r.cell_to_particle == Approx(7.29).epsilon(2e-3));
}
