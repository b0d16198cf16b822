#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "literature/table4_loader.hpp"
#include "solver/core/input_error.hpp"

using namespace cfddem::literature;
using Catch::Matchers::Contains;

namespace {
std::string with_rows(const std::string& rows) { return std::string(table4_header()) + "\n" + rows; }
const std::string kGoodRow = "1,Amritkar et al.,47,3D,G-S,1.2,31.26,9.16,3.41,NS,as printed\n";
}  // namespace

TEST_CASE("the curated Table 4 has 47 valid cases from 35 papers", "[literature]") {
  const auto t = load_table4(embedded_table4(), kEmbeddedTable4Name);
  REQUIRE(t.cases.size() == 47);
  std::set<int> refs;
  for (const auto& c : t.cases) refs.insert(c.reference);
  CHECK(refs.size() == 35);  // "Total 35 papers with 47 study cases" (Table 4 footnote)
  CHECK(t.cases.front().author == "Amritkar et al.");
  CHECK(t.cases.front().particle_diameter == Approx(1.2e-3));
  CHECK(t.cases.back().method == VoidFractionMethod::pcm);
  for (const auto& c : t.cases) CHECK_FALSE(c.note.empty());
}

TEST_CASE("the seed's own inconsistent row is reported with both values, not fixed", "[literature]") {
  const auto t = load_table4(embedded_table4(), kEmbeddedTable4Name);
  REQUIRE(t.identity_violations.size() == 1);
  const auto& v = t.identity_violations[0];
  CHECK(v.author == "van Wachem et al.");
  CHECK(v.number == 43);
  CHECK(v.line == 44);
  CHECK(v.printed == 130.93);
  CHECK(v.product == Approx(21.21 * 6.47));
  CHECK(v.deviation == Approx(21.21 * 6.47 / 130.93 - 1.0));
  CHECK(t.cases[42].domain_to_particle == 130.93);  // kept as printed
}

TEST_CASE("every other row satisfies S_d/d_p = (S_d/S_c)(S_c/d_p) within 1 %", "[literature]") {
  const auto t = load_table4(embedded_table4(), kEmbeddedTable4Name);
  for (const auto& c : t.cases) {
    if (c.number == 43) continue;
    INFO("case " << c.number);
    CHECK(std::abs(c.domain_to_cell * c.cell_to_particle / c.domain_to_particle - 1.0) <= 0.01);
  }
}

TEST_CASE("malformed rows name the line, the column, the value and the rule", "[literature][bad-input]") {
  const auto fails = [](const std::string& text, const std::string& a, const std::string& b) {
    INFO(text);
    CHECK_THROWS_WITH(load_table4(text, "t.csv"), Contains(a) && Contains(b));
  };
  fails(with_rows("1,Amritkar et al.,47,3D,G-S,1.2,31.26,9.16,3.41,NS\n"), "t.csv:2", "has 10 fields");
  fails(with_rows("1,Amritkar et al.,47,3D,G-S,abc,31.26,9.16,3.41,NS,x\n"), "t.csv:2: d_p_mm", "'abc' must be a number");
  fails(with_rows("1,Amritkar et al.,47,3D,G-S,-1.2,31.26,9.16,3.41,NS,x\n"), "d_p_mm", "must be positive");
  fails(with_rows("1,Amritkar et al.,47,3D,G-S,0,31.26,9.16,3.41,NS,x\n"), "d_p_mm", "must be positive");
  fails(with_rows("1,Amritkar et al.,47,4D,G-S,1.2,31.26,9.16,3.41,NS,x\n"), "dimension", "one of 2D, Pseudo2D, 3D");
  fails(with_rows("1,Amritkar et al.,47,3D,G-G,1.2,31.26,9.16,3.41,NS,x\n"), "system", "one of G-S, L-S");
  fails(with_rows("1,Amritkar et al.,47,3D,G-S,1.2,31.26,9.16,3.41,VOF,x\n"), "method", "one of PCM");
  fails(with_rows("1,,47,3D,G-S,1.2,31.26,9.16,3.41,NS,x\n"), "author", "required");
  fails(with_rows("1,A,47,3D,G-S,1.2,31.26,9.16,3.41,NS,\n"), "note", "required");
  fails(with_rows("1,A,4.7,3D,G-S,1.2,31.26,9.16,3.41,NS,x\n"), "ref", "whole number");
  fails(with_rows("1,A,47,3D,G-S,1.2,nan,9.16,3.41,NS,x\n"), "Sd_over_dp", "must be a number");
  fails(with_rows("1,A,47,3D,G-S,1.2,31.26,9.16,3.41,NS,\"open\n"), "t.csv:2", "unterminated");
  fails(with_rows(kGoodRow + kGoodRow), "t.csv:3: case", "repeats");
  fails("case,author\n" + kGoodRow, "t.csv:1", "must be the header");
  fails("", "t.csv", "is empty");
  fails(with_rows(""), "t.csv", "no cases");
}

TEST_CASE("blank lines and CRLF line ends are accepted", "[literature]") {
  std::string crlf = kGoodRow;
  crlf.insert(crlf.size() - 1, "\r");
  const auto t = load_table4(std::string(table4_header()) + "\r\n\n" + crlf + "\n", "t.csv");
  REQUIRE(t.cases.size() == 1);
  CHECK(t.cases[0].note == "as printed");
  CHECK(t.identity_violations.empty());
}

TEST_CASE("a file that cannot be read is an input error", "[literature][bad-input]") {
  CHECK_THROWS_AS(load_table4_file("/nonexistent/table.csv"), cfddem::core::InputError);
}
