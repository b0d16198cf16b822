#pragma once
// Quantiles of the normal and Student's t distributions, for confidence intervals: the studies'
// estimates (studies/signal/estimate.hpp) and the run's own intervals of its probe averages
// (solver/probes/batch_means.hpp).

namespace cfddem::core {

// Student's t quantile t_{p, nu} for p in (0.5, 1), nu >= 1: the Cornish-Fisher expansion of
// Abramowitz & Stegun 26.7.5 in the normal quantile, exact for nu = 1 and 2 (closed forms), within
// 2e-3 of the tables from nu = 3 on.
double student_t_quantile(double p, double nu);

// The standard normal quantile z_p for p in (0, 1) (Acklam's rational approximation refined by one
// Halley step, relative error below 1e-12).
double normal_quantile(double p);

}  // namespace cfddem::core
