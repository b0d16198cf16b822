#pragma once
// Mean, standard deviation and extremes of a signal over its statistics window (the
// seed's Table 3 quotes mean and SD of pressure and voidage at 45 mm).
#include <vector>

namespace cfddem::signal {

struct Summary {
  std::size_t samples;
  double mean;
  double standard_deviation;  // sample SD (divisor n - 1)
  double minimum;
  double maximum;
};

Summary summarize(const std::vector<double>& values);

}  // namespace cfddem::signal
