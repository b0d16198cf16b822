#include "solver/dem/settle_bed.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::dem {

long settle_steps(const SettleSpec& spec, const std::string& field) {
  const double steps = spec.duration / spec.dem.time_step;
  if (!(spec.duration > 0.0 && std::isfinite(spec.duration)))
    throw core::InputError(field, fmt::format("{}", spec.duration), "must be a positive finite time (s)");
  if (!(steps <= kMaxSettleSteps))
    throw core::InputError(field, fmt::format("{}", spec.duration),
                           fmt::format("is {:.3g} DEM steps of {:g} s; a settling takes at most {:.0e} steps", steps,
                                       spec.dem.time_step, kMaxSettleSteps));
  return std::max(1L, std::lround(steps));
}

Engine settle_bed(const SettleSpec& spec, const std::function<void(const Engine&, const BedStatistics&)>& progress) {
  const long total = settle_steps(spec, "duration");
  DemSettings dem = spec.dem;
  dem.walls.lo = spec.pour.box_lo;
  dem.walls.hi = spec.pour.box_hi;
  Engine engine(poured_bed(spec.pour), dem);
  const long chunk = std::max(1L, std::lround(spec.report_interval / dem.time_step));
  while (engine.step_count() < total) {
    engine.run(std::min(chunk, total - engine.step_count()));
    if (progress) progress(engine, bed_statistics(engine));
  }
  return engine;
}

}  // namespace cfddem::dem
