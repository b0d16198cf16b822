#pragma once
// A fluid step that blew up (non-finite value or a velocity above the stated limit): the run
// stops with the step, the SIMPLE iteration, the field and the cell where it was found
// (programs map it to exit code 1).
#include <stdexcept>
#include <string>

#include "solver/core/types.hpp"

namespace cfddem::gas {

class GasDivergence : public std::runtime_error {
 public:
  GasDivergence(long step, int iteration, std::string field, core::Index3 location, double value);

  long step() const noexcept { return step_; }
  int iteration() const noexcept { return iteration_; }
  const std::string& field() const noexcept { return field_; }
  const core::Index3& location() const noexcept { return location_; }

 private:
  long step_;
  int iteration_;
  std::string field_;
  core::Index3 location_;
};

}  // namespace cfddem::gas
