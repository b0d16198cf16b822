// `cfddem-bench coupled --warm-up`: the bench warms a scene up to the state `cfddem run` leaves at
// that time, bit for bit, so its bubbling records can be reproduced from the commit alone; and a
// record's end state is the same on one thread or two.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("bench");
  return dir;
}

cfddem::test::CommandResult shell(const std::string& command) { return cfddem::test::run_command(command, scratch()); }

// The small bed (a poured bed: its particles start falling, so every step changes them) until `duration`.
fs::path small_bed(double duration) {
  json scene = json::parse(cfddem::test::slurp(fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes" / "small_bed.json"));
  scene["time"]["duration"] = duration;
  scene["statistics"]["window"] = {0.0, duration};
  const fs::path file = scratch() / "small_bed.json";
  std::ofstream(file) << scene.dump(2);
  return file;
}

// The records of one `cfddem-bench coupled` call on the small bed, exact method, 3 timed steps.
json bench(const fs::path& scene, const std::string& start, const std::string& threads) {
  const auto r = shell("env OMP_WAIT_POLICY=passive '" CFDDEM_BENCH_BIN "' coupled --scene '" + scene.string() +
                       "' --methods exact --scales 1 --steps 3 --threads " + threads + " --json " + start);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

}  // namespace

TEST_CASE("the bench's warm-up reaches the state cfddem run leaves, on any thread count", "[bench][cli]") {
  const fs::path scene = small_bed(0.01), run = scratch() / "run";
  const auto made = shell("'" CFDDEM_BIN "' run '" + scene.string() + "' --out '" + run.string() + "' --threads 1 --keep-state");
  INFO(made.err);
  REQUIRE(made.exit_code == 0);

  const json warmed = bench(scene, "--warm-up 0.01", "1,2");
  const json kept = bench(scene, "--from-state '" + (run / "state.bin").string() + "'", "1");
  const json settled = bench(scene, "", "1");
  REQUIRE(warmed.size() == 2);
  for (const auto& r : warmed) {
    CHECK(r.at("start_time").get<double>() == Approx(0.01).margin(1e-12));
    CHECK(r.at("warm_up_seconds").get<double>() == 0.01);
    CHECK(r.at("end_particles_crc32") == kept.at(0).at("end_particles_crc32"));
    CHECK(r.at("simple_iterations_per_step") == kept.at(0).at("simple_iterations_per_step"));
  }
  // The check can fail: from the initial bed the same three steps end elsewhere.
  CHECK(settled.at(0).at("start_time").get<double>() == 0.0);
  CHECK(settled.at(0).at("end_particles_crc32") != kept.at(0).at("end_particles_crc32"));
}

TEST_CASE("the bench takes a state's particles onto another grid, and its whole state onto its own only", "[bench][cli]") {
  const fs::path scene = small_bed(0.01), run = scratch() / "run_for_particles";
  REQUIRE(shell("'" CFDDEM_BIN "' run '" + scene.string() + "' --out '" + run.string() + "' --threads 1 --keep-state").exit_code == 0);
  const std::string state = " '" + (run / "state.bin").string() + "'";

  const json coarse = bench(scene, "--cells 4,1,12 --untimed-steps 5 --particles-from" + state, "1");
  CHECK(coarse.at(0).at("start_time").get<double>() == Approx(0.01).margin(1e-12));
  CHECK(coarse.at(0).at("cells") == json::array({4, 1, 12}));
  CHECK(coarse.at(0).at("untimed_steps") == 5);
  // The same particles on their own grid, with the gas of the run or the scene's initial gas: the
  // gas at the particles differs, so do the particles three steps on.
  const json own_gas = bench(scene, "--untimed-steps 5 --from-state" + state, "1");
  const json initial_gas = bench(scene, "--untimed-steps 5 --particles-from" + state, "1");
  CHECK(own_gas.at(0).at("end_particles_crc32") != initial_gas.at(0).at("end_particles_crc32"));

  const auto refused = shell("'" CFDDEM_BENCH_BIN "' coupled --scene '" + scene.string() +
                             "' --cells 4,1,12 --methods exact --scales 1 --steps 1 --threads 1 --from-state" + state);
  CHECK(refused.exit_code == 2);
  CHECK(refused.out.empty());
}
