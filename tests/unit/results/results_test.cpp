#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "reports/results/campaign_results.hpp"
#include "reports/results/experiment.hpp"
#include "reports/results/particle_snapshot.hpp"
#include "reports/results/run_metrics.hpp"
#include "solver/core/input_error.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem::results;
using nlohmann::json;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

// A results folder as cfddem-study leaves it: one done, one failed, one pending run. The done
// run's p 45 mm is 300 + 80 sin(2 pi 2.5 t) sampled every ms over 0-3 s.
// ctest runs test cases in parallel processes: each gets its own folder.
fs::path make_results(const std::string& name) {
  static const fs::path root = cfddem::test::scratch_folder("results-test");
  const fs::path dir = root / name / "c1";
  fs::remove_all(dir);
  fs::create_directories(dir / "quick" / "runs" / "a");
  fs::create_directories(dir / "quick" / "failed" / "b");
  std::ofstream(dir / "campaign.json") << json{{"name", "sweep"}, {"study", "pcm_critical"}, {"description", "d"}}.dump();
  std::ofstream(dir / "quick" / "plan.json")
      << json{{"runs", {{{"id", "a"}, {"parameters", {{"m", "pcm"}}}}, {{"id", "b"}, {"parameters", {{"m", "exact"}}}},
                        {{"id", "c"}, {"parameters", {{"m", "kernel"}}}}}}}.dump();
  std::ofstream(dir / "quick" / "failed" / "b" / "run.json") << json{{"diagnosis", "diverged at step 12"}}.dump();
  const fs::path a = dir / "quick" / "runs" / "a";
  std::ofstream(a / "run.json") << json{{"wall_seconds", 12.5}}.dump();
  std::ofstream(a / "resolved_scene.json")
      << json{{"void_fraction", {{"method", "pcm"}, {"clamp", 0.35}}},
              {"gas", {{"convection", "quick"}, {"inlet_velocity", 0.9}}},
              {"coupling", {{"interpolation", "cell_gradient"}, {"drag_coupling", "semi_implicit"}}},
              {"time", {{"duration", 3.0}}}, {"statistics", {{"window", {1.0, 3.0}}}},
              {"domain", {{"size", {0.09, 0.008, 0.5}}}}, {"particles", {{"diameter", 1.545e-3}}}}.dump();
  const auto stat = [](double mean, double sd, double lo, double hi) {
    return json{{"mean", mean}, {"sd", sd}, {"min", lo}, {"max", hi}};
  };
  std::ofstream(a / "summary.json") << json{{"cells", {13, 1, 74}}, {"cell_to_particle", 4.66}, {"domain_to_cell", 9.87},
                                            {"wall_seconds", 30.0}, {"simulated_seconds", 3.0},
                                            {"simple_iterations_per_step", 5.5}, {"statistics_window", {1.0, 3.0}},
                                            {"statistics", {{"pressure_z45mm", stat(300, 56.6, 220, 380)},
                                                            {"pressure_point0", stat(310, 60, 200, 1234)},
                                                            {"psi_m", stat(1e-3, 1e-4, 0, 0.02)}}}}.dump();
  std::ofstream series(a / "series.csv");
  series << "time,pressure_z45mm\n";
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * 1e-3;
    series << fmt::format("{:.6f},{:.9g}\n", t, 300 + 80 * std::sin(2 * M_PI * 2.5 * t));
  }
  return dir;
}

}  // namespace

TEST_CASE("a results folder reads as done, failed and pending runs in plan order", "[results]") {
  const fs::path dir = make_results("states");
  const auto all = read_results(dir.parent_path());
  REQUIRE(all.size() == 1);
  const auto& c = all[0];
  CHECK(c.name == "sweep");
  CHECK(c.study == "pcm_critical");
  REQUIRE(c.profiles.size() == 1);
  const auto& p = c.profiles[0];
  CHECK(p.duration == 3.0);
  CHECK(p.statistics_window == std::array<double, 2>{1.0, 3.0});
  REQUIRE(p.runs.size() == 3);
  CHECK(p.runs[0].state == "done");
  CHECK(p.runs[0].wall_seconds == 12.5);
  CHECK(p.runs[1].state == "failed");
  CHECK(p.runs[1].diagnosis == "diverged at step 12");
  CHECK(p.runs[2].state == "pending");
  CHECK(p.count("done") == 1);
  CHECK_THROWS_WITH(read_results(dir / "quick"), Contains("holds no campaign results"));
}

TEST_CASE("run metrics come from the summary, the frequency from the series", "[results]") {
  const auto c = read_campaign_results(make_results("metrics"));
  const auto m = metrics_of(c.profiles[0].runs[0]);
  CHECK(m.method == "pcm");
  REQUIRE(m.clamp);
  CHECK(*m.clamp == 0.35);
  CHECK(m.local_pressure_max == 1234);
  CHECK(m.psi_m_max == 0.02);
  CHECK(m.wall_per_simulated() == 10.0);
  CHECK(std::isnan(m.pressure_5mm_mean));  // no such probe in this scene
  // Welch over 2 s: bins 1 Hz apart; the parabolic peak refinement lands within half a bin.
  CHECK(m.pressure_frequency.resolution == Approx(1.0).epsilon(0.01));
  CHECK(m.pressure_frequency.value == Approx(2.5).margin(0.5));
  // A window shorter than kMinSpectrumWindow resolves no frequency.
  const auto short_window = dominant_frequency(c.profiles[0].runs[0].folder / "series.csv", "pressure_z45mm", 1.0, 1.5);
  CHECK(std::isnan(short_window.value));
}

TEST_CASE("the experiment's pressure trace: SD and dominant frequency", "[results][experiment]") {
  const auto e = read_experimental_pressure();
  // validation-data/README.md: SD about 82 Pa, major peaks about 0.45 s apart, PSD peak near 2.4 Hz.
  CHECK(e.sd == Approx(82).margin(6));
  CHECK(e.spectrum_peak_frequency == Approx(2.4).margin(0.3));
  CHECK(e.trace_frequency == Approx(2.2).margin(0.6));
  // With the runs' own estimators: 6.4 periods give three segments of 1 s (frequency_estimate.hpp),
  // whose peaks' mean sits within its interval of the Welch peak; t(2) = 4.30 makes that interval
  // wider than the lower limit's 25 % tolerance.
  CHECK(e.frequency_estimate.effective_samples == 3);
  CHECK(std::abs(e.frequency_estimate.value - e.trace_frequency) < e.frequency_estimate.half_width());
  CHECK(e.frequency_estimate.half_width() > 0.25 * e.frequency_estimate.value);
  CHECK(e.sd_estimate.value == Approx(e.sd).epsilon(0.02));
  CHECK(e.sd_estimate.half_width() > 1.96 * e.sd_estimate.standard_error);  // pays t, not 1.96
  CHECK_THROWS_AS(read_experimental_pressure("/nonexistent"), cfddem::core::InputError);
}

TEST_CASE("particle snapshots are read back from the run's VTK files in time order", "[results][snapshot]") {
  const auto c = read_campaign_results(make_results("snapshots"));
  RunResult run = c.profiles[0].runs[0];
  run.scene["output"] = {{"vtk_every", 0.05}};
  fs::create_directories(run.folder / "vtk");
  const std::string two = "# vtk DataFile Version 4.2\ncfddem particles\nASCII\nDATASET POLYDATA\nPOINTS 2 double\n"
                          "0.01 0.002 0.03\n0.04 0.005 0.06\nVERTICES 2 4\n1 0\n1 1\n";
  std::ofstream(run.folder / "vtk" / "particles_000012.vtk") << two;
  std::ofstream(run.folder / "vtk" / "particles_000003.vtk") << two;
  std::ofstream(run.folder / "vtk" / "gas_000003.vtk") << "not particles";
  const auto shots = particle_snapshots(run);
  REQUIRE(shots.size() == 2);
  CHECK(shots[0].time == Approx(0.15));
  CHECK(shots[1].time == Approx(0.60));
  const auto points = read_vtk_points(shots[1].file);
  REQUIRE(points.size() == 2);
  CHECK(points[1] == std::array<double, 3>{0.04, 0.005, 0.06});
  std::ofstream(run.folder / "vtk" / "particles_000013.vtk") << "POINTS 3 double\n0 0 0\n";
  CHECK_THROWS_WITH(read_vtk_points(run.folder / "vtk" / "particles_000013.vtk"), Contains("holds fewer points"));
  run.scene["output"]["vtk_every"] = 0;
  CHECK(particle_snapshots(run).empty());
}

TEST_CASE("a run's S_c/d_p and S_d/S_c follow its sweep's measure, else its mesh's rule", "[results][sizes]") {
  const auto c = read_campaign_results(make_results("sizes"));
  RunResult run = c.profiles[0].runs[0];  // 13 x 1 x 74 cells of 90 x 8 x 500 mm, d_p 1.545 mm
  // No grid axis: one cell in depth, so area based, as cfddem-advise rates the mesh. By hand:
  // sqrt(6.923 x 6.757) = 6.839 mm = 4.427 d_p; sqrt(90 x 500) / 6.839 = 31.02.
  auto m = metrics_of(run);
  CHECK(m.size_dims == cfddem::core::SizeDims::two_d);
  CHECK(m.cell_to_particle == Approx(4.427).epsilon(1e-3));
  CHECK(m.domain_to_cell == Approx(31.02).epsilon(1e-3));
  // Volume based, as a sweep of the reference bed planned it (grid_target): (6.923 x 8 x 6.757)^(1/3).
  CHECK(m.volume_based.cell_to_particle == Approx(4.664).epsilon(1e-3));
  CHECK(m.volume_based.domain_to_cell == Approx(9.872).epsilon(1e-3));
  run.parameters = {{"ratio", {{"target", 4.6}, {"cells", {13, 1, 74}}, {"cell_to_particle", m.volume_based.cell_to_particle}}}};
  m = metrics_of(run);
  CHECK(m.size_dims == cfddem::core::SizeDims::three_d);
  CHECK(m.cell_to_particle == m.volume_based.cell_to_particle);
  // A sweep measured two ways (a one-cell-deep grid beside a deeper one, no grid axis) becomes volume based.
  run.parameters = {{"m", "pcm"}};
  std::vector<RunMetrics> sweep = {metrics_of(run), metrics_of(run)};
  sweep[1].cells = {26, 2, 140};
  sweep[1].size_dims = cfddem::core::SizeDims::three_d;
  use_sweep_size_measure(sweep);
  CHECK(sweep[0].size_dims == cfddem::core::SizeDims::three_d);
  CHECK(sweep[0].cell_to_particle == sweep[0].volume_based.cell_to_particle);
}
