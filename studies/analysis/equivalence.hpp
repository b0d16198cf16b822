#pragma once
// Verdicts that respect uncertainty, in the manner of an equivalence test (Schuirmann's two one-sided
// tests, with the interval at its stated level): a measured quantity passes an acceptance band
// when its whole interval lies inside the band, fails when the interval lies wholly outside it, and is
// undecided when the interval straddles an edge. Undecided points are shown, never forced.
#include <string_view>

namespace cfddem::analysis {

enum class Verdict { pass, fail, undecided };

std::string_view to_string(Verdict v);

struct Interval {
  double lower, upper;
};

// `measured` against the acceptance band `band`; a degenerate interval (lower = upper) is a plain
// comparison, a non-finite one undecided.
Verdict equivalence_verdict(Interval measured, Interval band);

// Both criteria must pass: fail if either fails, pass if both pass, undecided otherwise.
Verdict both(Verdict a, Verdict b);

// The interval of a / b for independent a +- a_half and b +- b_half (95 % half-widths), by the delta
// method: relative half-widths add in quadrature. NaN half-widths give a degenerate interval.
Interval ratio_interval(double a, double a_half, double b, double b_half);

}  // namespace cfddem::analysis
