#include "studies/campaign/run_progress.hpp"

#include <fstream>
#include <regex>
#include <string>

#include "solver/core/json_object.hpp"
#include "studies/campaign/adaptive_run.hpp"

namespace cfddem::campaign {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The last "t = T / END s, R wall s per simulated s" of the solver's progress (progress_printer.cpp);
// the log holds them joined by carriage returns where it was a terminal's.
std::optional<json> last_progress_line(const fs::path& log) {
  std::ifstream in(log, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const std::regex line(R"(t = ([0-9.eE+-]+) / ([0-9.eE+-]+) s, ([0-9.eE+-]+) wall s per simulated s)");
  std::optional<json> last;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it)
    last = json{{"simulated", std::stod((*it)[1])},
                {"segment_end", std::stod((*it)[2])},
                {"wall_per_simulated", std::stod((*it)[3])}};
  return last;
}

}  // namespace

std::optional<json> run_progress(const fs::path& staging) {
  std::optional<json> out = last_progress_line(staging / "log.txt");
  const fs::path file = staging / kAdaptiveProgressFile;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return out;
  json adaptive;
  try {
    adaptive = core::read_json_file(file, kAdaptiveProgressFile);
  } catch (const std::exception&) {
    return out;  // being replaced as we read: the next status shows it
  }
  if (!out) out = json::object();
  (*out)["adaptive"] = adaptive;
  if (out->contains("simulated") && adaptive.contains("projected_duration")) {
    const double left = adaptive.at("projected_duration").get<double>() - out->at("simulated").get<double>();
    (*out)["remaining_wall_hours"] = std::max(0.0, left) * out->at("wall_per_simulated").get<double>() / 3600.0;
  }
  return out;
}

}  // namespace cfddem::campaign
