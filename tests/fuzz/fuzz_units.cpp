// libFuzzer target: the lengths, length triples and cell counts users type on command lines
// ("1.545mm", "90x8x500mm", "36x3x200"). Each parse gives finite positive values or InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "solver/core/input_error.hpp"
#include "solver/core/units.hpp"

namespace {
void require(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  namespace core = cfddem::core;
  try {
    const double l = core::parse_length(text, "--dp");
    require(std::isfinite(l) && l > 0);
  } catch (const core::InputError&) {
  }
  try {
    for (const double l : core::parse_length_triple(text, "--domain")) require(std::isfinite(l) && l > 0);
  } catch (const core::InputError&) {
  }
  try {
    for (const int n : core::parse_count_triple(text, "--cells")) require(n >= 1 && n <= core::kMaxCellsPerAxis);
  } catch (const core::InputError&) {
  }
  return 0;
}
