// The report's advice table against the closed forms of the reference map (seed Eqs. 14, 18-19):
// S_c from (S_c/d_p)_min d_p to S_d / (S_d/S_c)_DR, PCM from (S_c/d_p)_PCM d_p, with S_d the
// volume-based (l_x l_y l_z)^(1/3) or, for a bed meshed one cell deep, also the area-based
// (l_x l_z)^(1/2).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "reports/findings/advice_table.hpp"

using namespace cfddem;

namespace {
results::RunMetrics run(core::Length3 domain, double d_p, std::array<int, 3> cells) {
  results::RunMetrics m;
  m.domain = domain;
  m.particle_diameter = d_p;
  m.cells = cells;
  return m;
}

// The leading number of "3.69 mm (2.39 d_p)".
double mm_of(const std::string& cell) { return std::stod(cell); }
}  // namespace

TEST_CASE("advice table: the reference bed under the seed's and measured criteria", "[findings][advice]") {
  const double d_p = 1.545e-3;
  const core::Length3 bed{0.09, 0.008, 0.5};
  // Two runs of the same bed, one of them one cell deep: the pseudo-2-D rows join the 3-D ones.
  const std::vector<results::RunMetrics> runs{run(bed, d_p, {26, 2, 140}), run(bed, d_p, {13, 1, 74})};
  refmap::Thresholds measured = refmap::kSeedThresholds;
  measured.pcm = {4.376, 0.096};
  const auto t = findings::advice_table(runs, measured);
  REQUIRE(t);
  REQUIRE(t->rows.size() == 4);
  const double s_d3 = std::cbrt(0.09 * 0.008 * 0.5), s_d2 = std::sqrt(0.09 * 0.5);
  for (const auto& row : t->rows) {
    const bool area = row[1].find("area") != std::string::npos;
    const bool seed = row[2] == "seed";
    INFO(row[1] << ", " << row[2]);
    CHECK(row[0] == "90 x 8 x 500 mm, d_p 1.545 mm");
    CHECK(std::stod(row[3]) == Approx((area ? s_d2 : s_d3) / d_p).epsilon(1e-3));
    CHECK(mm_of(row[4]) == Approx(1.63 * d_p * 1e3).epsilon(2e-3));
    CHECK(mm_of(row[5]) == Approx((area ? s_d2 : s_d3) / 19.3 * 1e3).epsilon(2e-3));
    if (area)  // alpha 137 admits PCM from (S_c/d_p)_PCM d_p; alpha 46 nowhere (needs 19.3 x 3.82 or 19.3 x 4.376)
      CHECK(std::stod(row[6].substr(5)) == Approx((seed ? 3.82 : 4.376) * d_p * 1e3).epsilon(2e-3));
    else
      CHECK(row[6].find(seed ? "needs alpha 73.73" : "needs alpha 84.46") != std::string::npos);
  }
}

TEST_CASE("advice table: one row pair per bed, none without a bed", "[findings][advice]") {
  const std::vector<results::RunMetrics> runs{run({0.28, 0.04, 1.0}, 2.5e-3, {35, 5, 125}),
                                              run({0.28, 0.04, 1.0}, 2.5e-3, {35, 5, 125})};
  const auto t = findings::advice_table(runs, refmap::kSeedThresholds);
  REQUIRE(t);
  CHECK(t->rows.size() == 2);  // volume-based only: no run is one cell deep
  CHECK_FALSE(findings::advice_table({}, refmap::kSeedThresholds));
}
