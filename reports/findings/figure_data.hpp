#pragma once
// Small helpers for the report's gnuplot figures: data inlined as datablocks so a figure
// is one script, and number formatting for tables.
#include <string>
#include <vector>

namespace cfddem::findings {

// `$name << EOD` ... `EOD` with one row per line; NaN written as "NaN" (gnuplot skips it).
std::string datablock(const std::string& name, const std::vector<std::vector<double>>& rows);

// A table cell: `digits` significant digits, "n/a" for NaN.
std::string number(double value, int digits = 3);
// Percent with `digits` significant digits.
std::string percent(double fraction, int digits = 2);
// "91.9 +- 8.1": the value to the precision of its interval's half-width (two figures), or the
// value alone when the half-width is unknown.
std::string with_interval(double value, double half_width);

}  // namespace cfddem::findings
