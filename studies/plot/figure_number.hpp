#pragma once
// Numbers as a figure prints them (ticks, labels, titles, legends): to the precision they carry,
// one rule for every figure. Without an uncertainty, three significant figures with trailing zeros
// dropped (2.375719 -> "2.38", 93 -> "93", 0.35 -> "0.35"; from 1000 on, the whole number). With an
// uncertainty u, to the decimal of u's second significant digit, never finer than three significant
// figures of the value (3.968631 +- 0.70 -> "3.97", 19.3 +- 0.92 -> "19.3", 3.82 +- 0.02 -> "3.82").
#include <string>

namespace cfddem::plot {

std::string figure_number(double value);
std::string figure_number(double value, double uncertainty);

}  // namespace cfddem::plot
