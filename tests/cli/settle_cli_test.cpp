// `cfddem settle` for any bed: a scene's domain, particles and contact settings, a count from the
// bed mass, a box that cannot hold the particles refused with the most it holds.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/cli_harness.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

const cfddem::test::Scratch scratch_folder{"settle"};
const fs::path& scratch() { return scratch_folder.dir(); }
using cfddem::test::kScenes;
using cfddem::test::slurp;

cfddem::test::CommandResult settle(const std::string& args) {
  return scratch_folder.shell("'" CFDDEM_BIN "' settle --threads 1 " + args);
}

// Data rows of a bed CSV (comment lines start with '#', then a header).
int rows_of(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  int rows = 0;
  bool header = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    ++rows;
  }
  return rows;
}

}  // namespace

TEST_CASE("settle takes a scene's box, particles and pour count", "[settle][cli]") {
  const fs::path out = scratch() / "small.csv";
  const auto r = settle("--scene '" + (kScenes / "small_bed.json").string() + "' --duration 0.05 --out '" + out.string() +
                        "' --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json s = json::parse(r.out);
  CHECK(s.at("particles") == 300);  // the scene's pour
  CHECK(rows_of(out) == 300);
  CHECK_THAT(slurp(out), Contains("box 0.024 x 0.006 x 0.072 m") && Contains("small_bed.json"));
  CHECK(s.at("simulated_s").get<double>() == Approx(0.05).margin(1e-5));
  CHECK(s.at("solid_fraction").get<double>() > 0.0);
  CHECK(s.contains("contacts_per_particle"));
  CHECK_THAT(r.err, Contains("settle: t ="));  // progress
}

TEST_CASE("settle counts the particles of a bed mass", "[settle][cli]") {
  // 2 g of 2 mm glass (2500 kg/m3): one sphere is 1.047e-5 kg, so 191 spheres.
  const fs::path out = scratch() / "glass.csv";
  const auto r = settle("--domain 20x10x60mm --dp 2mm --density 2500 --mass 0.002 --duration 0.05 --out '" +
                        out.string() + "' --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out).at("particles") == 191);
  CHECK(rows_of(out) == 191);
  CHECK_THAT(slurp(out), Contains("d 0.002 m, 2500 kg/m3"));
}

TEST_CASE("settle pours a size distribution, each size its share of the particles", "[settle][cli]") {
  // 2 g of glass by mass: 1/9 in 1 mm spheres, 8/9 in 2 mm: equal numbers, mean mass
  // 2500 pi/6 (1 + 8)/2 mm^3 = 5.89e-6 kg, so 340 spheres, 170 of each.
  std::ofstream(scratch() / "psd.csv") << "# sieve fractions\ndiameter,mass_fraction\n0.001,1\n0.002,8\n";
  const fs::path out = scratch() / "mixed.csv";
  const auto r = settle("--domain 20x10x60mm --dp-file '" + (scratch() / "psd.csv").string() +
                        "' --density 2500 --mass 0.002 --duration 0.05 --out '" + out.string() + "' --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(r.out).at("particles") == 340);
  std::istringstream in(slurp(out));
  int small = 0, large = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'i') continue;
    std::istringstream fields(line);  // id,x,y,z,radius,density
    std::string field;
    for (int column = 0; column < 5; ++column) std::getline(fields, field, ',');
    const double radius = std::stod(field);
    small += radius == 0.0005 ? 1 : 0;
    large += radius == 0.001 ? 1 : 0;
  }
  CHECK(small == 170);
  CHECK(large == 170);
  CHECK_THAT(slurp(out), Contains("d 0.001-0.002 from") && Contains("2 sizes, d_32 0.0018"));
  const auto both = settle("--dp 2mm --dp-file '" + (scratch() / "psd.csv").string() + "' --out '" +
                           (scratch() / "never_mixed.csv").string() + "'");
  CHECK(both.exit_code == 2);
  CHECK_THAT(both.err, Contains("--dp-file") && Contains("cannot be combined with --dp"));
  CHECK_FALSE(fs::exists(scratch() / "never_mixed.csv"));
}

TEST_CASE("settle refuses what it cannot pour, naming the flag", "[settle][cli][bad-input]") {
  const fs::path out = scratch() / "never.csv";
  struct Case {
    std::string args;
    const char* says;
  };
  for (const Case& c : {Case{"--particles 10 --mass 0.1", "--mass"},
                        Case{"--domain 20x10x60mm --dp 2mm --particles 100000", "holds at most"},
                        Case{"--domain 20x10x60mm --dp 2mm --density 2500 --mass 10", "--mass"},
                        Case{"--mass -1", "--mass"},
                        Case{"--density -5 --particles 5", "--density"},
                        Case{"--dp 0 --particles 5", "--dp"},
                        Case{"--domain 20x10mm --particles 5", "--domain"},
                        Case{"--scene /nonexistent/scene.json", "/nonexistent/scene.json"}}) {
    const auto r = settle(c.args + " --out '" + out.string() + "'");
    INFO(c.args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(c.says));
    CHECK_FALSE(fs::exists(out));
  }
}
