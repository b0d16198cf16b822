#pragma once
// Where a run in progress stands, read from its staging folder for `cfddem-study status`: the
// solver's last progress line in log.txt (the simulated time, the end of the segment it runs to,
// wall s per simulated s) and, for an adaptive run, its kAdaptiveProgressFile (adaptive_run.hpp:
// the targets read at its last end and the end each would need by the square-root rule).
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

namespace cfddem::campaign {

// {"simulated", "segment_end", "wall_per_simulated"} where the log has a progress line, plus
// {"adaptive": the progress file, "remaining_wall_hours": to the projected end at the last rate}
// where the run is adaptive and has read its targets; nothing where the folder shows neither.
std::optional<nlohmann::json> run_progress(const std::filesystem::path& staging);

}  // namespace cfddem::campaign
