#pragma once
// Pours a loose bed (poured_bed) into the box and lets it settle under gravity for a fixed simulated
// time, as the LIGGGHTS anchor does (0.6 s = 120,000 steps of 5e-6 s, reports/generated/dem/liggghts/in.settle).
#include <functional>

#include "solver/dem/bed_statistics.hpp"
#include "solver/dem/poured_bed.hpp"

namespace cfddem::dem {

struct SettleSpec {
  PourSpec pour;
  DemSettings dem;           // walls are set from pour.box_lo/box_hi
  Real duration = 0.6;       // simulated seconds
  Real report_interval = 0.05;
};

// Runs the settling; `progress` is called every report_interval of simulated time.
// Returns the engine holding the settled bed.
Engine settle_bed(const SettleSpec& spec, const std::function<void(const Engine&, const BedStatistics&)>& progress);

}  // namespace cfddem::dem
