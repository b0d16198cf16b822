// Field averages and probe lines of a real run (the small bed, 8 x 2 x 24 cells of 3 mm): checked
// against the run's own series, the bed's particle volume, the cells a line passes through, and an
// extension against the uninterrupted run.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solver/core/quantiles.hpp"
#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const cfddem::test::Scratch scratch_folder{"field-average"};
const fs::path& scratch() { return scratch_folder.dir(); }
using cfddem::test::kScenes;
using cfddem::test::slurp;

cfddem::test::CommandResult shell(const std::string& command) { return scratch_folder.shell(command); }

// The small bed with field averages and a line along the cell centres of row j = 0, k = 15 (z 46.5 mm).
fs::path averaged_scene(const std::string& name, double duration) {
  json scene = json::parse(slurp(kScenes / "small_bed.json"));
  scene["time"]["duration"] = duration;
  scene["statistics"]["window"] = {0.005, duration};
  scene["output"]["field_averages"] = true;
  scene["probes"]["lines"] = {{{"name", "row"}, {"from", {0.0015, 0.0015, 0.0465}}, {"to", {0.0225, 0.0015, 0.0465}},
                               {"points", 8}},
                              {{"name", "slant"}, {"from", {0.001, 0.001, 0.01}}, {"to", {0.02, 0.005, 0.05}},
                               {"points", 5}, {"series", true}}};
  // A plane on the cell centres of the front row of cells, and one between the centres in x.
  scene["probes"]["planes"] = {{{"name", "front"}, {"origin", {0.0015, 0.0015, 0.0015}}, {"u_end", {0.0225, 0.0015, 0.0015}},
                                {"v_end", {0.0015, 0.0015, 0.0705}}, {"points", {8, 24}}},
                               {{"name", "between"}, {"origin", {0.003, 0.0015, 0.0465}}, {"u_end", {0.003, 0.0045, 0.0465}},
                                {"v_end", {0.021, 0.0015, 0.0465}}, {"points", {2, 7}}}};
  const fs::path file = scratch() / (name + ".json");
  std::ofstream(file) << scene.dump(2);
  return file;
}

int run(const fs::path& scene, const fs::path& out, const std::string& more = "") {
  return shell("'" CFDDEM_BIN "' run '" + scene.string() + "' --out '" + out.string() + "' --threads 1 " + more).exit_code;
}

// A CSV as rows of named numbers.
std::vector<std::map<std::string, double>> read_csv(const fs::path& file) {
  std::istringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::map<std::string, double> row;
    std::string cell;
    for (std::size_t i = 0; std::getline(r, cell, ','); ++i) row[names.at(i)] = std::stod(cell);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("field averages agree with the run's series, its particles and its lines", "[run][cli][field_average]") {
  const fs::path out = scratch() / "averaged";
  REQUIRE(run(averaged_scene("averaged", 0.02), out) == 0);
  const json summary = json::parse(slurp(out / "summary.json"));
  CHECK(summary.at("field_averages").at("files") ==
        json::array({"field_average.vtk", "field_average.csv", "line_row.csv", "line_slant.csv", "plane_front.csv",
                     "plane_between.csv"}));
  const auto cells = read_csv(out / "field_average.csv");
  REQUIRE(cells.size() == 8 * 2 * 24);
  // The voidage probe (mid-width, mid-depth, 45 mm: cell 4, 1, 15) is that cell's value in every
  // row: the series' mean over the window is the cell's mean void fraction.
  double sum = 0;
  int rows = 0;
  for (const auto& r : read_csv(out / "series.csv")) {
    if (r.at("time") < 0.005 - 1e-12) continue;
    sum += r.at("voidage_point0");
    ++rows;
  }
  REQUIRE(rows == static_cast<int>(summary.at("field_averages").at("samples").get<double>()));
  const auto& probe_cell = cells[4 + 8 * (1 + 2 * 15)];
  CHECK(probe_cell.at("void_fraction_mean") == Approx(sum / rows).epsilon(1e-8));
  // The binned solids volume adds up to the bed's 300 particles of 1.545 mm in every sample.
  double solids = 0;
  for (const auto& c : cells) solids += c.at("solids_volume_fraction") * 27e-9;
  CHECK(solids == Approx(300 * M_PI / 6 * std::pow(1.545e-3, 3)).epsilon(1e-7));
  // A line through cell centres samples those cells exactly.
  const auto line = read_csv(out / "line_row.csv");
  REQUIRE(line.size() == 8);
  for (int i = 0; i < 8; ++i) {
    const auto& c = cells[i + 8 * (0 + 2 * 15)];
    INFO("cell " << i);
    CHECK(line[i].at("s") == Approx(0.003 * i).margin(1e-12));
    for (const char* f : {"void_fraction_mean", "pressure_mean", "gas_w_mean", "void_fraction_sd"})
      CHECK(line[i].at(f) == Approx(c.at(f)).epsilon(1e-7).margin(1e-12));
    if (c.at("solids_volume_fraction") > 0)
      CHECK(line[i].at("particle_w_mean") == Approx(c.at("particle_w_mean")).epsilon(1e-6).margin(1e-12));
  }
}

TEST_CASE("a plane samples cell centres exactly and halfway between them as their mean", "[run][cli][field_average]") {
  const fs::path out = scratch() / "planes";
  REQUIRE(run(averaged_scene("planes", 0.01), out) == 0);
  const auto cells = read_csv(out / "field_average.csv");
  const auto cell = [&](int i, int j, int k) -> const std::map<std::string, double>& { return cells.at(i + 8 * (j + 2 * k)); };
  const auto front = read_csv(out / "plane_front.csv");
  REQUIRE(front.size() == 8 * 24);
  for (int k = 0; k < 24; ++k)
    for (int i = 0; i < 8; ++i) {
      const auto& p = front[i + 8 * k];
      INFO("cell " << i << ", 0, " << k);
      CHECK(p.at("s") == Approx(0.003 * i).margin(1e-12));
      CHECK(p.at("t") == Approx(0.003 * k).margin(1e-12));
      for (const char* f : {"void_fraction_mean", "pressure_mean", "gas_w_mean"})
        CHECK(p.at(f) == Approx(cell(i, 0, k).at(f)).epsilon(1e-7).margin(1e-12));
    }
  // u runs across the depth (two centres), v along x between the centres of cells i and i + 1.
  const auto between = read_csv(out / "plane_between.csv");
  REQUIRE(between.size() == 2 * 7);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 2; ++j) {
      const auto& p = between[j + 2 * i];
      INFO("between cells " << i << " and " << i + 1 << ", row " << j);
      CHECK(p.at("x") == Approx(0.003 * (i + 1)).margin(1e-12));
      for (const char* f : {"void_fraction_mean", "pressure_mean"})
        CHECK(p.at(f) == Approx(0.5 * (cell(i, j, 15).at(f) + cell(i + 1, j, 15).at(f))).epsilon(1e-7).margin(1e-12));
    }
}

TEST_CASE("a line's series holds every row, and its window mean is the line's averaged profile",
          "[run][cli][field_average][series]") {
  const fs::path out = scratch() / "series";
  REQUIRE(run(averaged_scene("series", 0.02), out) == 0);
  const auto series = read_csv(out / "line_slant_series.csv"), rows = read_csv(out / "series.csv");
  REQUIRE(series.size() == rows.size());
  REQUIRE(series.front().size() == 1 + 2 * 5);
  // Interpolation is linear: the mean of the interpolated samples is the interpolated mean.
  const auto profile = read_csv(out / "line_slant.csv");
  for (int k = 0; k < 5; ++k) {
    double eps = 0, p = 0;
    int n = 0;
    for (const auto& r : series) {
      if (r.at("time") < 0.005 - 1e-12) continue;
      eps += r.at("void_fraction_" + std::to_string(k));
      p += r.at("pressure_" + std::to_string(k));
      ++n;
    }
    INFO("point " << k);
    CHECK(profile[k].at("void_fraction_mean") == Approx(eps / n).epsilon(1e-8));
    CHECK(profile[k].at("pressure_mean") == Approx(p / n).epsilon(1e-8));
  }
  // The profile's interval of each point's mean void fraction is the batch means' of the same
  // samples (solver/probes/batch_means.hpp): B = 10, batches of the smallest power of two m that
  // leaves fewer than 2B of them; the partial last batch counts in the mean only.
  std::vector<const std::map<std::string, double>*> window;
  for (const auto& r : series)
    if (r.at("time") >= 0.005 - 1e-12) window.push_back(&r);
  const std::size_t n = window.size();
  std::size_t m = 1;
  while (n / m >= 20) m *= 2;
  const std::size_t batches = n / m;
  REQUIRE(batches >= 10);
  const json intervals = json::parse(slurp(out / "summary.json")).at("field_averages").at("intervals");
  CHECK(intervals.at("batches") == batches);
  CHECK(intervals.at("batch_samples") == m);
  CHECK(intervals.at("level") == 0.95);
  for (int k = 0; k < 5; ++k) {
    std::vector<double> means(batches, 0.0);
    for (std::size_t b = 0; b < batches; ++b)
      for (std::size_t t = b * m; t < (b + 1) * m; ++t) means[b] += window[t]->at("void_fraction_" + std::to_string(k)) / double(m);
    double mean = 0, square = 0;
    for (const double x : means) mean += x / double(batches);
    for (const double x : means) square += (x - mean) * (x - mean);
    const double half = cfddem::core::student_t_quantile(0.975, double(batches - 1)) * std::sqrt(square / double(batches - 1)) *
                        std::sqrt(double(m) / double(n));
    INFO("point " << k);
    CHECK(profile[k].at("void_fraction_ci") == Approx(half).epsilon(1e-6).margin(1e-12));
  }
  // Any CSV with a time column gets its intervals from cfddem-study analyze.
  const auto a = shell("'" CFDDEM_STUDY_BIN "' analyze '" + (out / "line_slant_series.csv").string() +
                       "' --column void_fraction_2 --window 0.005:0.02 --json");
  INFO(a.err);
  CHECK(a.exit_code == 0);
}

TEST_CASE("an extended run's field averages are the uninterrupted run's", "[run][cli][field_average][extend]") {
  const fs::path part = scratch() / "part", whole = scratch() / "whole";
  REQUIRE(run(averaged_scene("part", 0.01), part, "--keep-state") == 0);
  REQUIRE(run(averaged_scene("whole", 0.02), whole) == 0);
  const json first = json::parse(slurp(part / "summary.json")).at("neighbour_list_builds");
  const auto r = shell("'" CFDDEM_BIN "' extend '" + part.string() + "' --duration 0.02 --threads 1");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // Each process counts its own list builds: the two halves add up to the whole run's.
  const json second = json::parse(slurp(part / "summary.json")).at("neighbour_list_builds");
  const json all = json::parse(slurp(whole / "summary.json")).at("neighbour_list_builds");
  CHECK(first.at("verlet").get<long>() > 0);
  CHECK(second.at("verlet").get<long>() > 0);
  CHECK(first.at("verlet").get<long>() + second.at("verlet").get<long>() == all.at("verlet").get<long>());
  CHECK(slurp(part / "field_average.csv") == slurp(whole / "field_average.csv"));
  CHECK(slurp(part / "line_row.csv") == slurp(whole / "line_row.csv"));
  CHECK(slurp(part / "line_slant_series.csv") == slurp(whole / "line_slant_series.csv"));
  // Averages hold every sample from the window's start: a later start is refused.
  const auto later = shell("'" CFDDEM_BIN "' extend '" + part.string() + "' --duration 0.03 --window 0.01:0.03");
  CHECK(later.exit_code == 2);
  CHECK(later.err.find("must start where the run's did") != std::string::npos);
}
