#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "studies/refmap/domain_advice.hpp"
#include "studies/refmap/grid_suggestions.hpp"

using namespace cfddem;
using refmap::Dims;

namespace {
const core::Length3 kReferenceBed{0.090, 0.008, 0.500};
constexpr double kDp = 1.545e-3;

bool allows_pcm(const refmap::GridSuggestion& g) {
  return std::find(g.verdict.methods.begin(), g.verdict.methods.end(), refmap::Method::pcm) != g.verdict.methods.end();
}

// Independent check: cell sizes from the counts, by Eq. 14, against the criteria.
void check_admissible(const core::Length3& l, const refmap::GridSuggestion& g, double d_p, Dims dims) {
  const double dx = l[0] / g.cells[0], dy = l[1] / g.cells[1], dz = l[2] / g.cells[2];
  const double sc = dims == Dims::three_d ? std::cbrt(dx * dy * dz) : std::sqrt(dx * dz);
  const double sd = dims == Dims::three_d ? std::cbrt(l[0] * l[1] * l[2]) : std::sqrt(l[0] * l[2]);
  INFO(g.cells[0] << "x" << g.cells[1] << "x" << g.cells[2]);
  CHECK(g.cell_size == Approx(sc).epsilon(1e-12));
  CHECK(sc / d_p >= 1.63);
  CHECK(sd / sc >= 19.3);
  CHECK(allows_pcm(g) == (sc / d_p >= 3.82));
}
}  // namespace

TEST_CASE("reference bed, 3-D: every suggested grid is admissible, coarse to fine", "[refmap][grids]") {
  const auto grids = refmap::suggest_grids(kReferenceBed, kDp, Dims::three_d, 4);
  REQUIRE(grids.size() >= 3);
  for (const auto& g : grids) {
    check_admissible(kReferenceBed, g, kDp, Dims::three_d);
    CHECK(g.aspect < 1.6);
    CHECK_FALSE(allows_pcm(g));
  }
  for (std::size_t i = 1; i < grids.size(); ++i) CHECK(grids[i].cell_size < grids[i - 1].cell_size);
}

TEST_CASE("reference bed, pseudo-2-D: one cell in depth, and one grid where PCM is admissible", "[refmap][grids]") {
  const auto grids = refmap::suggest_grids(kReferenceBed, kDp, Dims::two_d, 4);
  REQUIRE(!grids.empty());
  for (const auto& g : grids) {
    CHECK(g.cells[1] == 1);
    check_admissible(kReferenceBed, g, kDp, Dims::two_d);
  }
  CHECK(std::any_of(grids.begin(), grids.end(), allows_pcm));
}

TEST_CASE("a PCM grid is always shown when PCM is admissible somewhere", "[refmap][grids]") {
  // alpha = 80: PCM only in [3.82, 4.15] d_p, a thin slice of the coarsest part.
  const core::Length3 cube{0.08, 0.08, 0.08};
  const auto grids = refmap::suggest_grids(cube, 1e-3, Dims::three_d, 4);
  REQUIRE(refmap::advise_domain(cube, 1e-3, Dims::three_d).pcm_admissible);
  CHECK(std::any_of(grids.begin(), grids.end(), allows_pcm));
}

TEST_CASE("no grid is suggested when the white region is empty", "[refmap][grids]") {
  CHECK(refmap::suggest_grids({0.03, 0.03, 0.03}, 1.2e-3, Dims::three_d, 4).empty());
}

TEST_CASE("suggestions are the best grids of their part, against brute force", "[refmap][grids]") {
  const core::Length3 domain{0.020, 0.012, 0.060};
  const double d_p = 0.5e-3;
  const int parts = 4;
  const auto a = refmap::advise_domain(domain, d_p, Dims::three_d);
  REQUIRE(a.admissible);
  const double lo = std::log(a.cell_size_min.value), hi = std::log(a.cell_size_max.value);
  const auto part_of = [&](double sc) {
    return std::min(parts - 1, static_cast<int>(std::floor((std::log(sc) - lo) / (hi - lo) * parts)));
  };
  // Best = clear of the error bands if any grid of the part is, then least aspect ratio.
  std::vector<double> best_aspect(parts, 1e300);
  std::vector<bool> part_has_clear(parts, false);
  for (int nx = 1; nx <= 40; ++nx)
    for (int ny = 1; ny <= 24; ++ny)
      for (int nz = 1; nz <= 120; ++nz) {
        const auto g = refmap::measure_grid(domain, {nx, ny, nz}, d_p, Dims::three_d);
        if (g.verdict.region != refmap::Region::ideal) continue;
        const int k = part_of(g.cell_size);
        const bool clear = !g.verdict.near_boundary();
        if (clear && !part_has_clear[k]) best_aspect[k] = 1e300;
        part_has_clear[k] = part_has_clear[k] || clear;
        if (clear == part_has_clear[k]) best_aspect[k] = std::min(best_aspect[k], g.aspect);
      }
  const auto grids = refmap::suggest_grids(domain, d_p, Dims::three_d, parts);
  const auto filled = std::count_if(best_aspect.begin(), best_aspect.end(), [](double b) { return b < 1e300; });
  CHECK(static_cast<long>(grids.size()) == filled);
  for (const auto& g : grids) {
    INFO(g.cells[0] << "x" << g.cells[1] << "x" << g.cells[2] << " S_c " << g.cell_size);
    CHECK(g.aspect == Approx(best_aspect[part_of(g.cell_size)]).epsilon(1e-12));
    CHECK(g.verdict.near_boundary() == !part_has_clear[part_of(g.cell_size)]);
  }
}
