// Determinism of `cfddem run`: one thread gives the same bytes run to run. Two threads may sum a
// particle's contact forces in another order (the DEM then agrees with one thread to round-off,
// tests/unit/dem/engine_threads_test.cpp), which a bubbling bed's chaos amplifies over time; the
// promise is that the summary figures of the small bed's 0.02 s stay within 0.5 % of one thread.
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

}  // namespace

TEST_CASE("one thread gives bit-identical results run to run", "[run][cli][determinism]") {
  const fs::path a = run_small_bed("one_a", 1), b = run_small_bed("one_b", 1);
  CHECK(slurp(a / "series.csv") == slurp(b / "series.csv"));
  const json sa = json::parse(slurp(a / "summary.json")), sb = json::parse(slurp(b / "summary.json"));
  CHECK(sa.at("statistics") == sb.at("statistics"));
  CHECK(sa.at("simple_iterations_per_step") == sb.at("simple_iterations_per_step"));
}

TEST_CASE("two threads agree with one thread within 0.5 % in the summary figures", "[run][cli][determinism]") {
  const json one = json::parse(slurp(run_small_bed("one", 1) / "summary.json"));
  const json two = json::parse(slurp(run_small_bed("two", 2) / "summary.json"));
  for (const char* column : {"pressure_z5mm", "pressure_z20mm", "bed_height", "max_pressure"}) {
    for (const char* figure : {"mean", "max"}) {
      const double a = one.at("statistics").at(column).at(figure), b = two.at("statistics").at(column).at(figure);
      INFO(column << " " << figure << ": one thread " << a << ", two threads " << b);
      CHECK(b == Approx(a).epsilon(0.005));
    }
  }
  CHECK(two.at("statistics").at("psi_m").at("max").get<double>() < 5e-6);
}
