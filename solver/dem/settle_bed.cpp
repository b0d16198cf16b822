#include "solver/dem/settle_bed.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::dem {

Engine settle_bed(const SettleSpec& spec, const std::function<void(const Engine&, const BedStatistics&)>& progress) {
  if (!(spec.duration > 0.0)) throw core::InputError("duration", fmt::format("{}", spec.duration), "must be positive");
  DemSettings dem = spec.dem;
  dem.walls.lo = spec.pour.box_lo;
  dem.walls.hi = spec.pour.box_hi;
  Engine engine(poured_bed(spec.pour), dem);
  const long total = std::lround(spec.duration / dem.time_step);
  const long chunk = std::max(1L, std::lround(spec.report_interval / dem.time_step));
  while (engine.step_count() < total) {
    engine.run(std::min(chunk, total - engine.step_count()));
    if (progress) progress(engine, bed_statistics(engine));
  }
  return engine;
}

}  // namespace cfddem::dem
