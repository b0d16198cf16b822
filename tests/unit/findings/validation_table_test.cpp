// The V&V 20 validation table's arithmetic on constructed numbers: E = S - D, u_num from the GCI of
// an exact power-law sequence, u_val = sqrt(u_num^2 + u_S^2 + u_D^2), and the verdict either side
// of 2 u_val.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "reports/findings/validation_table.hpp"

using namespace cfddem;

namespace {
results::RunMetrics grid(double ratio, double sd, double se) {
  results::RunMetrics m;
  m.cell_to_particle = ratio;
  m.pressure_45mm_sd = sd;
  m.pressure_45mm_sd_standard_error = se;
  return m;
}
}  // namespace

TEST_CASE("validation: E, u_num from the GCI, u_val and the verdict", "[findings][validation]") {
  // SD(h) = 80 + 2 h^2 on h = 1, 2, 4: the GCI of the finest is 1.25 x its true relative error.
  const auto a = grid(1, 82, 3), b = grid(2, 88, 3), c = grid(4, 112, 3);
  const std::vector<const results::RunMetrics*> runs{&c, &a, &b};
  results::ExperimentalPressure e;
  e.sd = 80;
  e.sd_standard_error = 4;
  const auto t = findings::validation_table(runs, e);
  REQUIRE(t);
  REQUIRE(t->rows.size() == 1);
  const auto& row = t->rows[0];
  CHECK(row[1] == "82");  // S: the finest grid's
  CHECK(row[3] == "2");   // E = 82 - 80
  const double u_num = 1.25 * 2.0 / 2;  // GCI x S / 2 = 1.25 (2 / 82) x 82 / 2
  CHECK(std::stod(row[4]) == Approx(u_num).epsilon(0.05));
  const double u_d = std::hypot(4.0, findings::kDigitisationError * 80);
  CHECK(std::stod(row[6]) == Approx(u_d).epsilon(0.05));
  CHECK(std::stod(row[8]) == Approx(std::sqrt(u_num * u_num + 9 + u_d * u_d)).epsilon(0.05));
  CHECK(row[9].find("within 2 u_val") != std::string::npos);
  e.sd = 60;  // E = 22 > 2 u_val (about 10)
  CHECK(findings::validation_table(runs, e)->rows[0][9].find("beyond 2 u_val") != std::string::npos);
}

TEST_CASE("validation: grid differences within the sampling intervals give no u_num", "[findings][validation]") {
  // 82, 84 and 81 Pa with 95 % half-widths of 1.96 x 3 Pa: every difference lies within its interval
  // (hypot 8.3 Pa), so the GCI is not formed and u_val holds u_S and u_D alone.
  auto a = grid(1, 82, 3), b = grid(2, 84, 3), c = grid(4, 81, 3);
  for (auto* g : {&a, &b, &c}) g->pressure_45mm_sd_half_width = 1.96 * 3;
  const std::vector<const results::RunMetrics*> runs{&a, &b, &c};
  results::ExperimentalPressure e;
  e.sd = 80;
  e.sd_standard_error = 4;
  const auto t = findings::validation_table(runs, e);
  REQUIRE(t);
  const auto& row = t->rows.at(0);
  CHECK(row[4].find("n/a") == 0);
  const double u_d = std::hypot(4.0, findings::kDigitisationError * 80);
  CHECK(std::stod(row[8]) == Approx(std::sqrt(9 + u_d * u_d)).epsilon(0.05));
}
