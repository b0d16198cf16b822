#include "solver/app/progress_printer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

namespace cfddem::app {

std::function<void(const simulation::Progress&)> progress_printer() {
  const bool terminal = ::isatty(2) != 0;
  auto last = std::make_shared<double>(-1.0);
  return [terminal, last](const simulation::Progress& p) {
    const double fraction = p.simulated / p.duration;
    const bool due = terminal ? p.wall - *last >= 1.0 : std::floor(fraction * 20) > std::floor(*last * 20);
    if (!due && fraction < 1.0) return;
    *last = terminal ? p.wall : fraction;
    // This segment's rate (a restarted run began at p.simulated_at_start), not the whole run's.
    const double advanced = p.simulated - p.simulated_at_start;
    const double rate = advanced > 0 ? (p.wall - p.wall_at_start) / advanced : 0;
    const double eta = std::max(0.0, rate * (p.duration - p.simulated));  // never "-0 s" at the end
    std::cerr << fmt::format("{}t = {:.4f} / {:.4g} s, {:.2f} wall s per simulated s, {} SIMPLE it., ETA {:.0f} s{}",
                             terminal ? "\r" : "", p.simulated, p.duration, rate, p.simple_iterations, eta,
                             terminal && fraction < 1.0 ? "" : "\n")
              << std::flush;
  };
}

}  // namespace cfddem::app
