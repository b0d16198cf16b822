// The one number format of every figure (studies/plot/figure_number.hpp), with exact answers.
#include <catch2/catch.hpp>

#include <limits>

#include "studies/plot/figure_number.hpp"

using cfddem::plot::figure_number;

TEST_CASE("a number alone reads to three significant figures, trailing zeros dropped", "[plot]") {
  CHECK(figure_number(3.968631077963083) == "3.97");
  CHECK(figure_number(2.375719833602692) == "2.38");
  CHECK(figure_number(19.381042166866997) == "19.4");
  CHECK(figure_number(93.0) == "93");
  CHECK(figure_number(0.35) == "0.35");
  CHECK(figure_number(0.0012345) == "0.00123");
  CHECK(figure_number(450.0) == "450");
  CHECK(figure_number(1234.6) == "1235");  // whole numbers from 1000 on
  CHECK(figure_number(0.0) == "0");
  CHECK(figure_number(-0.0004) == "-0.0004");
  CHECK(figure_number(-1e-20) == "-0.00000000000000000001");
  CHECK(figure_number(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("a number with an uncertainty reads to the uncertainty's second digit, at most three figures", "[plot]") {
  CHECK(figure_number(3.968631077963083, 0.70) == "3.97");  // issue 29: the tick that read 3.968631077963083
  CHECK(figure_number(3.82, 0.02) == "3.82");
  CHECK(figure_number(19.3, 0.92) == "19.3");
  CHECK(figure_number(1.63, 0.07) == "1.63");
  CHECK(figure_number(19.3, 30.0) == "19");                // a band wider than the value keeps the units
  CHECK(figure_number(512.34, 6.4) == "512");
  CHECK(figure_number(2.36, 0.21) == "2.36");
  CHECK(figure_number(4.0, 0.0) == "4");                    // no uncertainty: three figures
}
