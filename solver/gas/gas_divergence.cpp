#include "solver/gas/gas_divergence.hpp"

#include <fmt/format.h>

namespace cfddem::gas {

GasDivergence::GasDivergence(long step, int iteration, std::string field, core::Index3 location, double value)
    : std::runtime_error(fmt::format("gas diverged at step {}, SIMPLE iteration {}: {} = {} at ({}, {}, {})", step,
                                     iteration, field, value, location[0], location[1], location[2])),
      step_(step),
      iteration_(iteration),
      field_(std::move(field)),
      location_(location) {}

}  // namespace cfddem::gas
