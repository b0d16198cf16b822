#include <catch2/catch.hpp>

#include <cmath>

#include "studies/refmap/domain_advice.hpp"

using namespace cfddem;
using refmap::Dims;

namespace {
const core::Length3 kReferenceBed{0.090, 0.008, 0.500};  // van Wachem et al. (2001), seed Table 2
constexpr double kDp = 1.545e-3;
constexpr double kMm = 1e-3;
}  // namespace

TEST_CASE("reference bed, 3-D: the advice's numbers by hand", "[refmap][reference-bed]") {
  const auto a = refmap::advise_domain(kReferenceBed, kDp, Dims::three_d);
  CHECK(a.domain_size == Approx(71.14 * kMm).margin(0.005 * kMm));
  CHECK(std::pow(a.domain_size, 3) == Approx(0.090 * 0.008 * 0.500).epsilon(1e-12));
  CHECK(a.alpha == Approx(46.04).margin(0.005));
  CHECK(a.cell_size_min.value == Approx(2.52 * kMm).margin(0.005 * kMm));
  CHECK(a.cell_size_max.value == Approx(3.69 * kMm).margin(0.005 * kMm));
  CHECK(a.admissible);
  CHECK_FALSE(a.pcm_admissible);
  CHECK_FALSE(a.pcm_admissible_within_band);
  CHECK(a.pcm_cell_size_min.value == Approx(3.82 * kDp));
  // Error bands of the interval ends: 1.63 +- 0.07 d_p and S_d / (19.3 -+ 0.92).
  CHECK(a.cell_size_min.band_low == Approx(1.56 * kDp));
  CHECK(a.cell_size_min.band_high == Approx(1.70 * kDp));
  CHECK(a.cell_size_max.band_low == Approx(a.domain_size / 20.22));
  CHECK(a.cell_size_max.band_high == Approx(a.domain_size / 18.38));
  REQUIRE(a.shortfalls.size() == 1);
  CHECK(a.shortfalls[0].criterion == "pcm");
  CHECK(a.shortfalls[0].best == Approx(46.044 / 3.82).epsilon(1e-4));
  CHECK(a.alpha_min_pcm == Approx(73.726));
}

TEST_CASE("reference bed, pseudo-2-D: area-based sizes match the seed's Table 4 row of Wu et al.", "[refmap]") {
  const auto a = refmap::advise_domain(kReferenceBed, kDp, Dims::two_d);
  CHECK(a.domain_size == Approx(std::sqrt(0.090 * 0.500)).epsilon(1e-12));
  CHECK(a.alpha == Approx(137.3).epsilon(5e-4));  // Table 4, Wu et al. (ref. 12): S_d/d_p = 137.3
  CHECK(a.admissible);
  CHECK(a.pcm_admissible);
  CHECK(a.cell_size_max.value == Approx(a.domain_size / 19.3));
  CHECK(a.shortfalls.empty());
}

TEST_CASE("an empty white region says which criterion would have to give and by how much", "[refmap]") {
  const core::Length3 cube{0.030, 0.030, 0.030};
  const double d = 1.2e-3;  // alpha = 25 < 31.46
  const auto a = refmap::advise_domain(cube, d, Dims::three_d);
  REQUIRE(a.alpha == Approx(25.0));
  CHECK_FALSE(a.admissible);
  CHECK_FALSE(a.admissible_within_band);  // 25 < 18.38 * 1.56 = 28.7
  REQUIRE(a.shortfalls.size() == 3);
  CHECK(a.shortfalls[0].criterion == "domain_resolution");
  CHECK(a.shortfalls[0].best == Approx(25.0 / 1.63));
  CHECK(a.shortfalls[0].relative == Approx(25.0 / 1.63 / 19.3 - 1.0));
  CHECK(a.shortfalls[1].criterion == "lower_limit");
  CHECK(a.shortfalls[1].best == Approx(25.0 / 19.3));
  CHECK(a.shortfalls[2].criterion == "alpha");
  CHECK(a.shortfalls[2].required == Approx(19.3 * 1.63));
  CHECK(a.alpha_min == Approx(31.459));
}

TEST_CASE("the white region opens exactly at alpha = 19.3 x 1.63", "[refmap]") {
  const double s = 0.1;
  const core::Length3 cube{s, s, s};
  const double alpha_min = 19.3 * 1.63;
  CHECK(refmap::advise_domain(cube, s / (alpha_min * (1 + 1e-9)), Dims::three_d).admissible);
  CHECK_FALSE(refmap::advise_domain(cube, s / (alpha_min * (1 - 1e-9)), Dims::three_d).admissible);
  CHECK(refmap::advise_domain(cube, s / (19.3 * 3.82 * (1 + 1e-9)), Dims::three_d).pcm_admissible);
  CHECK_FALSE(refmap::advise_domain(cube, s / (19.3 * 3.82 * (1 - 1e-9)), Dims::three_d).pcm_admissible);
  // Within the bands: 18.38 x 1.56 = 28.67.
  CHECK(refmap::advise_domain(cube, s / 29.0, Dims::three_d).admissible_within_band);
  CHECK_FALSE(refmap::advise_domain(cube, s / 29.0, Dims::three_d).admissible);
}
