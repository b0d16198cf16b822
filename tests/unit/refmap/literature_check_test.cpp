#include <catch2/catch.hpp>

#include <set>

#include "studies/refmap/literature_check.hpp"

using namespace cfddem;

namespace {
const literature::LiteratureTable& table() {
  static const auto t = literature::load_table4(literature::embedded_table4(), "table4");
  return t;
}
const refmap::CaseVerdict& case_number(const refmap::LiteratureCheck& c, int n) {
  for (const auto& v : c.cases)
    if (v.study->number == n) return v;
  throw std::runtime_error("no such case");
}
}  // namespace

TEST_CASE("80.9 % of the 47 literature cases are ideal at the seed's precision", "[refmap][literature]") {
  const auto check = refmap::check_literature(table().cases);
  REQUIRE(check.cases.size() == 47);
  CHECK(check.inside_seed_precision == 38);
  CHECK(std::round(check.percent(check.inside_seed_precision) * 10.0) / 10.0 == Approx(80.9));  // seed, under Fig. 12
  CHECK(check.inside_strict == 37);
  CHECK(check.inside_error_band == 40);
}

TEST_CASE("the one case that flips with precision is Feng et al. at S_c/d_p = 1.625", "[refmap][literature]") {
  const auto check = refmap::check_literature(table().cases);
  std::set<int> flips;
  for (const auto& v : check.cases)
    if (v.inside_seed_precision != v.inside_strict) flips.insert(v.study->number);
  CHECK(flips == std::set<int>{19});
  CHECK(case_number(check, 19).study->author == "Feng et al.");
}

TEST_CASE("the questionable cases and those in an error band are the expected ones", "[refmap][literature]") {
  const auto check = refmap::check_literature(table().cases);
  std::set<int> outside, near;
  for (const auto& v : check.cases) {
    if (!v.inside_strict) outside.insert(v.study->number);
    if (v.verdict.near_boundary()) near.insert(v.study->number);
  }
  // By hand from Table 4: S_d/S_c < 19.3 (1, 5, 6, 9, 25, 26, 37) or S_c/d_p < 1.63 (13, 15, 19).
  CHECK(outside == std::set<int>{1, 5, 6, 9, 13, 15, 19, 25, 26, 37});
  // |S_c/d_p - 1.63| <= 0.07 (19) or |S_d/S_c - 19.3| <= 0.92 (10, 15, 16: 20; 26: 18.71; 37: 18.47).
  CHECK(near == std::set<int>{10, 15, 16, 19, 26, 37});
  CHECK(check.near_boundary == 6);
}

TEST_CASE("methods used against Eq. 19 are flagged", "[refmap][literature]") {
  const auto check = refmap::check_literature(table().cases);
  CHECK(case_number(check, 14).method_allowed);        // Wu et al., PCM at S_c/d_p 6.47
  CHECK_FALSE(case_number(check, 47).method_allowed);  // Tsuji et al. 1993, PCM at 3.54 < 3.82
  CHECK_FALSE(case_number(check, 37).method_allowed);  // Zhong et al., PCM but S_d/S_c 18.47
  CHECK_FALSE(case_number(check, 13).method_allowed);  // Wang et al., analytical at S_c/d_p 0.94
  CHECK(case_number(check, 1).method_allowed);         // not specified: not judged
}
