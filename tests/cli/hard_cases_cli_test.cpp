// Hard numerical cases run through `cfddem run` end to end: they must complete and
// report, not crash. PCM with the clamp at S_c/d_p 1.29 (the seed's unstable corner of Fig. 3),
// cells smaller than the particle along all three axes, particles exactly on grid nodes, on
// cell faces and touching a wall.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path& scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("hard-cases");
  return dir;
}
const fs::path kSmallBed = fs::path(CFDDEM_SOURCE_DIR) / "solver" / "scenes" / "small_bed.json";

// Runs `scene` (the small bed with edits) on one thread; returns its summary.
json run(const std::string& name, const json& scene) {
  const fs::path file = scratch() / (name + ".json"), out = scratch() / name;
  std::ofstream(file) << scene.dump(2);
  const auto r = cfddem::test::run_command(
      "'" CFDDEM_BIN "' run '" + file.string() + "' --out '" + out.string() + "' --threads 1 --json", scratch());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

json small_bed() { return json::parse(cfddem::test::slurp(kSmallBed)); }

// Every statistic of the summary is a finite number.
void check_all_finite(const json& summary) {
  for (const auto& [column, figures] : summary.at("statistics").items())
    for (const auto& [figure, value] : figures.items()) {
      INFO(column << " " << figure);
      CHECK(std::isfinite(value.get<double>()));
    }
}

}  // namespace

TEST_CASE("PCM with the clamp at S_c/d_p 1.29 on a settled bed completes and reports its failure modes", "[run][cli][hard]") {
  json scene = small_bed();
  scene["grid"] = {{"cells", {12, 3, 36}}};  // 2 mm cells: S_c/d_p 1.29
  scene["void_fraction"] = {{"method", "pcm"}, {"clamp", 0.35}};
  scene["gas"]["inlet_velocity"] = 0.3;  // below fluidisation: the poured bed settles into a packing
  scene["particles"]["initial"]["pour"]["fill_height"] = 0.02;
  scene["time"]["duration"] = 0.05;
  scene["statistics"]["window"] = {0.04, 0.05};
  const json s = run("pcm_1.29", scene);
  CHECK(s.at("cell_to_particle").get<double>() == Approx(1.2945).epsilon(1e-3));
  const json& st = s.at("statistics");
  // Cells that hold several particle centres go below zero unclamped; the clamp takes the excess
  // and says how much, and the gas then cannot conserve mass (the seed's PCM psi_m reaches 30 %).
  CHECK(st.at("min_void_fraction_unclamped").at("min").get<double>() < 0.35);
  CHECK(st.at("clamped_cells").at("max").get<double>() >= 1);
  CHECK(st.at("clamped_volume").at("max").get<double>() > 0);
  CHECK(st.at("psi_m").at("max").get<double>() > 0.01);
  CHECK(st.at("min_void_fraction_unclamped").at("min").get<double>() < st.at("max_void_fraction").at("max").get<double>());
  check_all_finite(s);
}

TEST_CASE("the exact method with cells smaller than the particle along every axis completes and conserves mass", "[run][cli][hard]") {
  json scene = small_bed();
  scene["grid"] = {{"cells", {19, 5, 58}}};  // 1.26 x 1.2 x 1.24 mm cells for a 1.545 mm particle
  scene["time"]["duration"] = 0.005;
  scene["statistics"]["window"] = {0.0025, 0.005};
  const json s = run("exact_0.8", scene);
  CHECK(s.at("cell_to_particle").get<double>() < 1.0);
  CHECK(s.at("statistics").at("psi_m").at("max").get<double>() < 5e-6);
  check_all_finite(s);
}

TEST_CASE("particles exactly on grid nodes, on cell faces and touching walls are mapped and run", "[run][cli][hard]") {
  const double r = 0.5 * 1.545e-3, dx = 0.024 / 8, dy = 0.006 / 2, dz = 0.072 / 24;  // the small bed's 8 x 2 x 24 grid
  std::ofstream bed(scratch() / "edge_bed.csv");
  bed << "id,x,y,z,radius,density\n";
  const double rows[][3] = {{2 * dx, dy, 3 * dz},          // a grid node: eight cells share it
                            {4 * dx, 0.5 * dy, 3 * dz},    // an x face
                            {r, dy, 5 * dz},               // touching the x = 0 wall, on the y face
                            {0.024 - r, 0.006 - r, r}};    // touching three walls in a corner of the box
  int id = 0;
  for (const auto& x : rows) bed << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},1150\n", id++, x[0], x[1], x[2], r);
  bed.close();
  for (const char* method : {"exact", "pcm", "satellite"}) {
    INFO(method);
    json scene = small_bed();
    scene["particles"]["initial"] = {{"bed_file", (scratch() / "edge_bed.csv").string()}};
    scene["void_fraction"] = {{"method", method}};
    scene["time"]["duration"] = 0.002;
    scene["statistics"]["window"] = {0.001, 0.002};
    const json s = run(std::string("edges_") + method, scene);
    CHECK(s.at("particles") == 4);
    check_all_finite(s);
  }
}
