#include "studies/analysis/equivalence.hpp"

#include <cmath>

namespace cfddem::analysis {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::pass: return "pass";
    case Verdict::fail: return "fail";
    case Verdict::undecided: return "undecided";
  }
  return "undecided";
}

Verdict equivalence_verdict(Interval m, Interval band) {
  if (!(std::isfinite(m.lower) && std::isfinite(m.upper))) return Verdict::undecided;
  if (m.lower >= band.lower && m.upper <= band.upper) return Verdict::pass;
  if (m.upper < band.lower || m.lower > band.upper) return Verdict::fail;
  return Verdict::undecided;
}

Verdict both(Verdict a, Verdict b) {
  if (a == Verdict::fail || b == Verdict::fail) return Verdict::fail;
  if (a == Verdict::pass && b == Verdict::pass) return Verdict::pass;
  return Verdict::undecided;
}

Interval ratio_interval(double a, double a_half, double b, double b_half) {
  const double r = a / b;
  const double ra = std::isfinite(a_half) ? a_half / std::abs(a) : 0.0;
  const double rb = std::isfinite(b_half) ? b_half / std::abs(b) : 0.0;
  const double half = std::abs(r) * std::hypot(ra, rb);
  return {r - half, r + half};
}

}  // namespace cfddem::analysis
