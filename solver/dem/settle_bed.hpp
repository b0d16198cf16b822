#pragma once
// Pours a loose bed (poured_bed) into the box and lets it settle under gravity for a fixed simulated
// time, as the LIGGGHTS anchor does (0.6 s = 120,000 steps of 5e-6 s, reports/generated/dem/liggghts/in.settle).
#include <functional>
#include <string>

#include "solver/dem/bed_statistics.hpp"
#include "solver/dem/poured_bed.hpp"

namespace cfddem::dem {

struct SettleSpec {
  PourSpec pour;
  DemSettings dem;           // walls are set from pour.box_lo/box_hi
  Real duration = 0.6;       // simulated seconds
  Real report_interval = 0.05;
};

// A settling of more DEM steps is refused (the reference bed settles in 6e4): a duration of 1e300 s
// would otherwise overflow the step count and "settle" in no step at all.
inline constexpr double kMaxSettleSteps = 1e9;

// The number of DEM steps of `spec`, or InputError naming `field` when it is not a positive count of
// at most kMaxSettleSteps.
long settle_steps(const SettleSpec& spec, const std::string& field);

// Runs the settling; `progress` is called every report_interval of simulated time.
// Returns the engine holding the settled bed.
Engine settle_bed(const SettleSpec& spec, const std::function<void(const Engine&, const BedStatistics&)>& progress);

}  // namespace cfddem::dem
