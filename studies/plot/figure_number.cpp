#include "studies/plot/figure_number.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cfddem::plot {

namespace {

// Decimals that show `digits` significant figures of x (none from 10^digits on).
int decimals_for(double x, int digits) {
  if (!(x != 0.0) || !std::isfinite(x)) return 0;
  return std::max(0, digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
}

std::string fixed(double value, int decimals) {
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

}  // namespace

std::string figure_number(double value) {
  if (!std::isfinite(value)) return fmt::format("{}", value);
  return fixed(value, decimals_for(value, 3));
}

std::string figure_number(double value, double uncertainty) {
  if (!std::isfinite(value)) return fmt::format("{}", value);
  if (!(uncertainty > 0.0) || !std::isfinite(uncertainty)) return figure_number(value);
  return fixed(value, std::min(decimals_for(value, 3), decimals_for(uncertainty, 2)));
}

}  // namespace cfddem::plot
