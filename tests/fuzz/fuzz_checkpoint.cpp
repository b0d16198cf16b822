// libFuzzer target: checkpoint and state bytes (solver/core/state_archive.hpp). The input is read
// twice: as a whole file, whose seal must refuse every damaged copy (flipped, truncated, extended)
// of the seeds, and as a payload sealed here, so the reads behind the seal meet arbitrary section
// names, lengths and sizes. Either the reads succeed or core::InputError is thrown; nothing else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "solver/core/input_error.hpp"
#include "solver/core/state_archive.hpp"

namespace {

namespace core = cfddem::core;

// The shape of a small state: what the seeds hold (tests/corpus/fuzz/checkpoint/).
void read_state(std::string bytes) {
  core::StateReader in(std::move(bytes), "checkpoint.bin");
  in.section("particles");
  std::vector<double> radius;
  std::vector<core::Vec3> position;
  in.values(radius, "radius");
  in.values(position, "position", static_cast<long>(radius.size()));
  (void)in.value<std::int64_t>();
  (void)in.text();
  in.section("end");
}

std::string sealed(const std::uint8_t* data, std::size_t size) {
  core::StateWriter out;
  for (std::size_t i = 0; i < size; ++i) out.value(static_cast<char>(data[i]));
  return out.sealed();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    read_state(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const core::InputError&) {
  }
  try {
    read_state(sealed(data, size));
  } catch (const core::InputError&) {
  }
  return 0;
}
