// libFuzzer target: any bytes as a scene file. Bad input must end in core::InputError (exit 2 in
// cfddem run); any other exception, a crash, a hang or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "solver/core/json_object.hpp"
#include "solver/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto json = cfddem::core::parse_json_text(text, "fuzz.json");
    const auto scene = cfddem::scene::parse_scene(json, "/nonexistent");
    (void)cfddem::scene::resolved_scene(scene).dump();
  } catch (const cfddem::core::InputError&) {
  }
  return 0;
}
