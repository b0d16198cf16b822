// Runs the installed-to-build-tree cfddem-advise as a user would.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

using Result = cfddem::test::CommandResult;
using cfddem::test::slurp;

fs::path scratch() {
  static const fs::path dir = cfddem::test::scratch_folder("cli");
  return dir;
}

Result run(const std::string& args, const std::string& env = "") {
  return cfddem::test::run_command(env + " '" CFDDEM_ADVISE_BIN "' " + args, scratch());
}

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

const std::string kBed = "--domain 90x8x500mm --dp 1.545mm";

}  // namespace

TEST_CASE("reference bed advice as printed", "[cli][reference-bed]") {
  const auto r = run(kBed);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Contains("S_d   = 71.14 mm"));
  CHECK_THAT(r.out, Contains("alpha = S_d/d_p = 46.04"));
  CHECK_THAT(r.out, Contains("from 2.518 mm"));
  CHECK_THAT(r.out, Contains("to   3.686 mm"));
  CHECK_THAT(r.out, Contains("PCM: admissible nowhere"));
  CHECK_THAT(r.out, Contains("Pseudo-2-D variant"));
}

TEST_CASE("reference bed advice as JSON, lengths in metres", "[cli][json]") {
  const auto r = run(kBed + " --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("S_d").get<double>() == Approx(0.07114).margin(5e-6));
  CHECK(j.at("alpha").get<double>() == Approx(46.04).margin(0.005));
  CHECK(j.at("cell_size_min").get<double>() == Approx(2.52e-3).margin(5e-6));
  CHECK(j.at("cell_size_max").get<double>() == Approx(3.69e-3).margin(5e-6));
  CHECK(j.at("pcm_admissible") == false);
  CHECK(j.at("dims") == "3d");
  CHECK(!j.at("grids").empty());
  CHECK(j.at("pseudo_2d").at("pcm_admissible") == true);
}

TEST_CASE("a mesh is classified with its margins", "[cli][json]") {
  const auto r = run(kBed + " --cells 36x3x200 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("S_c").get<double>() == Approx(std::cbrt(2.5e-3 * (8e-3 / 3) * 2.5e-3)));
  CHECK(j.at("cell_to_particle").get<double>() == Approx(j.at("S_c").get<double>() / 1.545e-3));
  CHECK(j.at("domain_to_cell").get<double>() == Approx(j.at("S_d").get<double>() / j.at("S_c").get<double>()));
  CHECK(j.at("region") == "ideal");
  CHECK(j.at("methods") == nlohmann::json::array({"analytical"}));
  CHECK(j.at("margins").at(0).at("in_band") == true);
  const auto pseudo = nlohmann::json::parse(run(kBed + " --cells 9x1x50 --json").out);
  CHECK(pseudo.at("dims") == "2d");  // one cell in depth: area-based sizes, as Table 4
  CHECK(pseudo.at("methods").size() == 2);
  const auto text = run(kBed + " --cell 2.5x8x2.5mm");
  CHECK_THAT(text.out, Contains("region: questionable") || Contains("region: ideal"));
  CHECK_THAT(text.out, Contains("margins:"));
}

TEST_CASE("a mixture uses the largest diameter and says so", "[cli]") {
  const auto r = run("--domain 90x8x500mm --dp 1mm,1.545mm --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("d_p").get<double>() == Approx(1.545e-3));
  CHECK(j.at("particle_diameters").size() == 2);
  CHECK_THAT(run("--domain 90x8x500mm --dp 1mm --dp 1.545mm").out, Contains("largest of 2 diameters"));
}

TEST_CASE("an empty white region says what would have to give", "[cli]") {
  const auto r = run("--domain 30x30x30mm --dp 1.2mm");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("No admissible cell size: alpha = 25.00 < 31.46"));
  CHECK_THAT(r.out, Contains("relax the domain resolution criterion by"));
  CHECK_THAT(r.out, Contains("relax the lower limit by"));
}

TEST_CASE("the literature totals", "[cli][literature]") {
  const auto j = nlohmann::json::parse(run("literature --json").out);
  CHECK(j.at("cases") == 47);
  CHECK(j.at("inside_seed_precision") == 38);
  CHECK(j.at("inside_strict") == 37);
  CHECK(j.at("inside_error_band") == 40);
  CHECK(j.at("verdicts").size() == 47);
  CHECK(j.at("identity_violations").size() == 1);
  const auto text = run("literature").out;
  CHECK_THAT(text, Contains("38 of 47 = 80.9 %"));
  CHECK_THAT(text, Contains("line 44 (case 43, van Wachem et al.)"));
}

TEST_CASE("figures are written as PNG, whole or not at all", "[cli][plot]") {
  const fs::path png = scratch() / "bed.png";
  const auto r = run(kBed + " --cells 36x3x200 --plot '" + png.string() + "'");
  REQUIRE(r.exit_code == 0);
  REQUIRE(fs::exists(png));
  CHECK(slurp(png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
  CHECK(fs::file_size(png) > 20000);
  const fs::path lit = scratch() / "lit.png";
  REQUIRE(run("literature --plot '" + lit.string() + "'").exit_code == 0);
  CHECK(fs::file_size(lit) > 20000);
  const fs::path map = scratch() / "map.png";
  REQUIRE(run("map --plot '" + map.string() + "'").exit_code == 0);
  CHECK(fs::exists(map));

  const fs::path failed = scratch() / "failed.png";
  const auto bad = run(kBed + " --plot '" + failed.string() + "'", "CFDDEM_GNUPLOT=/bin/false");
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Contains("gnuplot failed"));
  CHECK_FALSE(fs::exists(failed));
  for (const auto& e : fs::directory_iterator(scratch())) CHECK(e.path().extension() != ".tmp");
}

TEST_CASE("a user's OpenFOAM case: the verdicts as JSON, with the histogram, the ParaView file and the cells' CSV",
          "[cli][case]") {
  const std::string graded = std::string(CFDDEM_SOURCE_DIR) + "/tests/fixtures/openfoam/graded_bed";
  const fs::path png = scratch() / "case.png", vtu = scratch() / "case.vtu", csv = scratch() / "case.csv";
  const auto r = run("case --openfoam '" + graded + "' --dp 1.545mm --json --plot '" + png.string() + "' --vtu '" +
                     vtu.string() + "' --cells-csv '" + csv.string() + "'");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("mesh_cells") == 216);
  CHECK(j.at("dims") == "2d");
  CHECK(j.at("regions").at("ideal").at("cells") == 66);  // unit_advise derives the counts from the grading
  CHECK(j.at("plot") == png.string());
  CHECK(slurp(png).substr(0, 8) == "\x89PNG\r\n\x1a\n");
  CHECK_THAT(slurp(vtu), Contains("<Piece NumberOfPoints=\"494\" NumberOfCells=\"216\">"));
  CHECK(lines(slurp(csv)) == 217);
  // The bed alone: the lower block's 120 cells.
  const auto bed = run("case --openfoam '" + graded + "' --dp 1.545mm --bed-height 0.1 --json");
  CHECK(nlohmann::json::parse(bed.out).at("advised_cells") == 120);
}

TEST_CASE("a user's MFiX project: its mesh and its particles read from the .mfx", "[cli][case]") {
  const std::string fixtures = std::string(CFDDEM_SOURCE_DIR) + "/tests/fixtures/mfix/";
  const auto r = run("case --mfix '" + fixtures + "bubbling_bed_2d.mfx' --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("format") == "MFiX project");
  CHECK(j.at("mesh_cells") == 675);
  CHECK(j.at("dims") == "2d");  // no_k: one cell deep
  CHECK(j.at("particle_diameter") == 0.004);
  CHECK(j.at("particle_diameter_source") == "d_p0(1) = 0.004 m, DEM");
  // Every cell 10 x 20 mm: S_c = sqrt(2) cm, S_c/d_p = 3.54, S_d = sqrt(0.15 x 0.9) = 0.367 m, S_d/S_c 26.
  CHECK(j.at("cell_to_particle_range")[0].get<double>() == Approx(std::sqrt(2e-4) / 0.004));
  CHECK(j.at("regions").at("ideal").at("cells") == 675);
  CHECK(j.at("methods_allowed").at("pcm") == 0);  // 3.54 < 3.82
  // --dp overrides the project's diameter; a CGP parcel is d_p0 stat_wt^(1/3); TFM phases are noted.
  const auto dp = nlohmann::json::parse(run("case --mfix '" + fixtures + "bubbling_bed_2d.mfx' --dp 2mm --json").out);
  CHECK(dp.at("particle_diameter") == 0.002);
  CHECK(dp.at("particle_diameter_source") == "--dp");
  const auto cgp = nlohmann::json::parse(run("case --mfix '" + fixtures + "stretched_bed_3d.mfx' --json").out);
  CHECK(cgp.at("mesh_cells") == 855);
  CHECK(cgp.at("particle_diameter").get<double>() == Approx(0.002));
  CHECK(cgp.at("notes").size() == 1);
  const auto text = run("case --mfix '" + fixtures + "stretched_bed_3d.mfx'");
  CHECK_THAT(text.out, Contains("Axes: MFiX x, y, z as x, y, z (gravity along z)"));
  CHECK_THAT(text.out, Contains("Note: solids phase 2 is TFM"));
  const auto both = run("case --mfix '" + fixtures + "bubbling_bed_2d.mfx' --openfoam x --json");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Contains("exactly one of --openfoam CASE and --mfix PROJECT.mfx is required"));
}

TEST_CASE("the a-priori PCM check of the settled reference bed, as JSON", "[cli][packed-bed]") {
  const std::string bed = std::string(CFDDEM_SOURCE_DIR) + "/solver/scenes/reference_bed_settled.csv";
  const auto r = run("packed-bed --bed '" + bed + "' --domain 90x8x500mm --cells 15x2x80 --cells 18x1x99 --json");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("particles") == 17560);
  REQUIRE(j.at("grids").size() == 2);
  CHECK(j.at("grids")[0].at("harmless") == false);  // S_c/d_p 3.44: the clamp removes particle volume
  CHECK(j.at("grids")[0].at("clamped_volume_fraction").get<double>() > 0);
  CHECK(j.at("grids")[1].at("harmless") == true);   // 3.80
  CHECK(j.at("critical_cell_to_particle").at("value").get<double>() == Approx((3.439 + 3.798) / 2).epsilon(1e-3));
}

TEST_CASE("bad input gives one line naming field, value and rule, exit 2 and no file", "[cli][bad-input]") {
  const fs::path png = scratch() / "never.png";
  const std::string plot = " --plot '" + png.string() + "'";
  const std::pair<std::string, std::string> cases[] = {
      {"--domain 90x8x500mm --dp 0", "--dp: '0' must be a positive length"},
      {"--domain 90x8x500mm --dp -1mm", "--dp: '-1mm' must be a positive length"},
      {"--domain 90x8x500mm --dp abc", "--dp: 'abc' is not a number with an optional unit"},
      {"--domain 90x8x500mm --dp 1.5in", "unknown unit 'in'"},
      {"--domain 90x8x500mm --dp 9mm", "--dp: '0.009 m' is larger than the domain along y"},
      {"--domain 90x8x500mm", "--dp: '' is required"},
      {"--dp 1mm", "--domain: '' is required"},
      {"--domain 90x8mm --dp 1mm", "--domain: '90x8mm' must be three lengths"},
      {"--domain 90x8x500furlong --dp 1mm", "unknown unit 'furlong'"},
      {kBed + " --cells 0x3x200", "--cells: '0x3x200' needs between 1"},
      {kBed + " --cells 36x3", "--cells: '36x3' must be three cell counts"},
      {kBed + " --cells 36x3.5x200", "must be three whole cell counts"},
      {kBed + " --cell 100x1x1mm", "--cell: '100x1x1mm' is larger than the domain along x"},
      {kBed + " --cell 1x1x1mm --cells 1x1x1", "cannot be combined"},
      {kBed + " --dims 4d", "--dims: '4d' must be 3d, 2d or auto"},
      {kBed + " --frobnicate", "frobnicate"},
      {kBed + " --plot /nonexistent/x.png", "--plot: '/nonexistent/x.png' is in a folder that does not exist"},
      {kBed + " --plot figure.pdf", "must name a .png file"},
      {"map", "--plot: '' is required"},
  };
  for (const auto& [args, message] : cases) {
    INFO(args);
    const auto r = run(args + (args.find("--plot") == std::string::npos && args != "map" ? plot : ""));
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err) == 1);
    CHECK_THAT(r.err, Contains(message));
    CHECK_FALSE(fs::exists(png));
  }
}

TEST_CASE("a malformed literature file is rejected with its line", "[cli][bad-input][literature]") {
  const fs::path data = scratch() / "bad.csv";
  std::ofstream(data) << "case,author,ref,dimension,system,d_p_mm,Sd_over_dp,Sd_over_Sc,Sc_over_dp,method,note\n"
                      << "1,A,47,3D,G-S,1.2,31.26,9.16,3.41,NS,x\n"
                      << "2,B,48,2D,G-S,one,31.26,9.16,3.41,NS,x\n";
  const fs::path png = scratch() / "lit-never.png";
  const auto r = run("literature --data '" + data.string() + "' --plot '" + png.string() + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("bad.csv:3: d_p_mm: 'one' must be a number"));
  CHECK(lines(r.err) == 1);
  CHECK_FALSE(fs::exists(png));
}

TEST_CASE("help is printed for every command", "[cli]") {
  CHECK(run("--help").exit_code == 0);
  CHECK_THAT(run("literature --help").out, Contains("--data"));
  CHECK_THAT(run("map --help").out, Contains("--plot"));
}

TEST_CASE("the pseudo-2-D variant is offered only for a thin bed", "[cli]") {
  CHECK(nlohmann::json::parse(run(kBed + " --json").out).contains("pseudo_2d"));
  const auto deep = run("--domain 0.3x0.3x1 --dp 2.5mm --json");
  REQUIRE(deep.exit_code == 0);
  CHECK_FALSE(nlohmann::json::parse(deep.out).contains("pseudo_2d"));
  CHECK_THAT(run("--domain 0.3x0.3x1 --dp 2.5mm").out, Contains("No pseudo-2-D variant"));
}

TEST_CASE("a thresholds file replaces the seed's criteria everywhere", "[cli][thresholds]") {
  const fs::path file = scratch() / "measured.json";
  std::ofstream(file) << R"({"pcm_cell_to_particle": {"value": 3.5, "band": 0.1},
                             "domain_to_cell": {"value": 15, "band": 1},
                             "min_cell_to_particle": {"value": 1.5, "band": 0.05}})";
  const auto j = nlohmann::json::parse(run(kBed + " --json --thresholds '" + file.string() + "'").out);
  CHECK(j.at("cell_size_max").get<double>() == Approx(j.at("S_d").get<double>() / 15.0));
  CHECK(j.at("thresholds_source") == file.string());
  const auto lit = nlohmann::json::parse(run("literature --json --thresholds '" + file.string() + "'").out);
  CHECK(lit.at("inside_strict").get<int>() > 37);
  std::ofstream(file) << R"({"pcm_cell_to_particle": {"value": 3.5}})";
  const auto bad = run(kBed + " --thresholds '" + file.string() + "'");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("pcm_cell_to_particle.band: '' is required"));
}
