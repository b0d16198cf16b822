// Determinism of `cfddem run`: the same bytes run to run and for any thread count. Each particle's
// contact forces are summed in list order (solver/dem/dem_engine.hpp) and the gas's residual sums
// layer by layer (solver/gas/parallel_loop.hpp LayerSums), so how the work is split, and how
// the DEM's threads are balanced by their measured speed, change no arithmetic.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("determinism");
  return dir;
}
const fs::path kSmallBed = fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes" / "small_bed.json";

using cfddem::test::slurp;

// Passive waiting: spinning OpenMP threads on a loaded CI machine would only cost time.
fs::path run_small_bed(const std::string& name, int threads) {
  const fs::path out = scratch() / name;
  const auto r = cfddem::test::run_command("env OMP_WAIT_POLICY=passive '" CFDDEM_BIN "' run '" + kSmallBed.string() +
                                               "' --out '" + out.string() + "' --threads " + std::to_string(threads),
                                           scratch());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return out;
}

// summary.json without what depends on the wall clock.
json physics_of(json summary) {
  // Counts of this process, not of the run: its wall time and how often its particles outran the skins.
  for (const char* key : {"wall_seconds", "particle_steps_per_second", "wall_seconds_by_part", "neighbour_list_builds"})
    summary.erase(key);
  return summary;
}

}  // namespace

TEST_CASE("1, 2 and 3 threads write the same series and summary, and so does a second run", "[run][cli][determinism]") {
  const fs::path one = run_small_bed("one", 1);
  const std::string series = slurp(one / "series.csv");
  const json summary = physics_of(json::parse(slurp(one / "summary.json")));
  CHECK(summary.at("statistics").at("psi_m").at("max").get<double>() < 5e-6);
  for (const int threads : {1, 2, 3}) {
    const fs::path again = run_small_bed("threads_" + std::to_string(threads), threads);
    INFO(threads << " threads");
    CHECK(slurp(again / "series.csv") == series);
    CHECK(physics_of(json::parse(slurp(again / "summary.json"))) == summary);
  }
}
