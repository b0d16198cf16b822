// libFuzzer target: any bytes as a campaign file (cfddem-study plan/run), over a small base scene
// written once beside it, expanded into runs for every profile. Bad input must end in
// core::InputError; any other exception, a crash, a hang or a sanitizer report is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/run_plan.hpp"

namespace {

std::filesystem::path campaign_file;

constexpr const char* kBaseScene = R"({"name": "fuzz", "domain": {"size": [0.024, 0.006, 0.072]},
  "grid": {"cells": [8, 2, 24]}, "gas": {"inlet_velocity": 1.2},
  "particles": {"diameter": 1.545e-3, "density": 1150, "initial": {"pour": {"count": 300, "seed": 3}}},
  "void_fraction": {"method": "exact", "clamp": null}, "time": {"duration": 0.02},
  "statistics": {"window": [0.01, 0.02]}})";

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto folder = std::filesystem::temp_directory_path() / ("cfddem-fuzz-campaign-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "base_scene.json") << kBaseScene;
  campaign_file = folder / "campaign.json";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto spec = cfddem::campaign::parse_campaign(cfddem::core::parse_json_text(text, "fuzz.json"), campaign_file);
    for (const auto& [name, profile] : spec.profiles) {
      for (const auto& run : cfddem::campaign::plan_runs(spec, name)) (void)run.scene.dump();
    }
  } catch (const cfddem::core::InputError&) {
  }
  return 0;
}
