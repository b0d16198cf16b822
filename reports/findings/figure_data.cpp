#include "reports/findings/figure_data.hpp"

#include <cmath>

#include <fmt/format.h>

#include "studies/plot/figure_number.hpp"

namespace cfddem::findings {

std::string datablock(const std::string& name, const std::vector<std::vector<double>>& rows) {
  std::string out = "$" + name + " << EOD\n";
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out += (i ? " " : "") + (std::isfinite(row[i]) ? fmt::format("{:.9g}", row[i]) : std::string("NaN"));
    }
    out += "\n";
  }
  return out + "EOD\n";
}

std::string number(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  return fmt::format("{:.{}g}", value, digits);
}

std::string with_interval(double value, double half_width) {
  if (!std::isfinite(value)) return "n/a";
  if (!(std::isfinite(half_width) && half_width > 0)) return number(value);
  return plot::figure_number(value, half_width) + " +- " + plot::figure_number(half_width, half_width);
}

std::string percent(double fraction, int digits) {
  if (!std::isfinite(fraction)) return "n/a";
  return fmt::format("{:.{}g} %", 100.0 * fraction, digits);
}

}  // namespace cfddem::findings
