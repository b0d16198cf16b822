#include <unistd.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "solver/core/input_error.hpp"
#include "studies/casemesh/cell_geometry.hpp"
#include "studies/casemesh/poly_mesh.hpp"
#include "tests/unit/casemesh/graded_cells.hpp"
#include "tests/scratch_folder.hpp"

using namespace cfddem::casemesh;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
const fs::path kFixtures = CFDDEM_OPENFOAM_FIXTURES;

// checkMesh's "Min volume = A. Max volume = B.  Total volume = C." of a fixture.
std::array<double, 3> check_mesh_volumes(const fs::path& log) {
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(R"(Min volume = ([0-9.e+-]+)\. Max volume = ([0-9.e+-]+)\.  Total volume = ([0-9.e+-]+)\.)")));
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

double total(const std::vector<double>& v) {
  double s = 0;
  for (const double x : v) s += x;
  return s;
}

fs::path scratch_copy(const std::string& fixture) {
  static const fs::path root = cfddem::test::scratch_folder("casemesh");
  const fs::path dir = root / fixture;
  fs::remove_all(dir);
  fs::create_directories(dir.parent_path());
  fs::copy(kFixtures / fixture / "constant" / "polyMesh", dir, fs::copy_options::recursive);
  return dir;
}

// Replaces the first `from` in a fixture file by `to`.
void edit(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), to);
  std::ofstream(file) << text;
}

std::string error_of(const fs::path& dir) {
  try {
    (void)cell_geometry(read_poly_mesh(dir));
  } catch (const cfddem::core::InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST_CASE("a graded two-block blockMesh bed has the cell volumes of its grading", "[casemesh][openfoam]") {
  const PolyMesh mesh = read_poly_mesh(kFixtures / "graded_bed");
  REQUIRE(mesh.cell_count == 216);  // checkMesh: cells 216
  CHECK(mesh.format == "OpenFOAM ascii polyMesh");
  const CellGeometry g = cell_geometry(mesh);
  // blockMesh numbers a block's cells x fastest; block 0 (12 x 1 x 10, z grading 2), then block 1
  // (12 x 1 x 8, z grading 0.5); x grows 3x in both.
  const auto dx = cfddem::testing::graded_cells(0.09, 12, 3.0), dz0 = cfddem::testing::graded_cells(0.1, 10, 2.0), dz1 = cfddem::testing::graded_cells(0.2, 8, 0.5);
  for (std::size_t c = 0; c < mesh.cell_count; ++c) {
    const bool upper = c >= 120;
    const std::size_t i = c % 12, k = (upper ? c - 120 : c) / 12;
    const double dz = upper ? dz1[k] : dz0[k];
    INFO("cell " << c);
    CHECK(g.volume[c] == Approx(dx[i] * 0.008 * dz).epsilon(1e-12));
    CHECK(g.upper[c][0] - g.lower[c][0] == Approx(dx[i]).epsilon(1e-12));
  }
  CHECK(total(g.volume) == Approx(0.09 * 0.008 * 0.3).epsilon(1e-14));
  const auto [lo, hi, sum] = check_mesh_volumes(kFixtures / "graded_bed" / "checkMesh.log");
  CHECK(*std::min_element(g.volume.begin(), g.volume.end()) == Approx(lo).epsilon(1e-12));
  CHECK(*std::max_element(g.volume.begin(), g.volume.end()) == Approx(hi).epsilon(1e-12));
  CHECK(total(g.volume) == Approx(sum).epsilon(1e-12));
}

TEST_CASE("binary and gzipped polyMeshes read as the same mesh", "[casemesh][openfoam]") {
  const PolyMesh ascii = read_poly_mesh(kFixtures / "graded_bed");
  for (const char* variant : {"graded_bed_binary", "graded_bed_ascii_gz"}) {
    INFO(variant);
    const PolyMesh m = read_poly_mesh(kFixtures / variant);
    CHECK(m.format == (std::string(variant) == "graded_bed_binary" ? "OpenFOAM binary polyMesh" : "OpenFOAM ascii polyMesh"));
    CHECK(m.points == ascii.points);  // 17 digits in ASCII: the same doubles
    CHECK(m.face_offsets == ascii.face_offsets);
    CHECK(m.face_points == ascii.face_points);
    CHECK(m.owner == ascii.owner);
    CHECK(m.neighbour == ascii.neighbour);
  }
}

TEST_CASE("general polyhedra (polyDualMesh) keep the box's volume and checkMesh's extremes", "[casemesh][openfoam]") {
  const PolyMesh mesh = read_poly_mesh(kFixtures / "box_3d_dual");
  CHECK(mesh.cell_count == 315);
  const CellGeometry g = cell_geometry(mesh);
  const auto [lo, hi, sum] = check_mesh_volumes(kFixtures / "box_3d_dual" / "checkMesh.log");
  CHECK(total(g.volume) == Approx(0.06 * 0.04 * 0.08).epsilon(1e-12));
  CHECK(total(g.volume) == Approx(sum).epsilon(1e-12));
  CHECK(*std::min_element(g.volume.begin(), g.volume.end()) == Approx(lo).epsilon(1e-10));
  CHECK(*std::max_element(g.volume.begin(), g.volume.end()) == Approx(hi).epsilon(1e-10));
  // The volume-weighted centroids average to the box's centre.
  cfddem::core::Vec3 moment = cfddem::core::Vec3::Zero();
  for (std::size_t c = 0; c < mesh.cell_count; ++c) moment += g.volume[c] * g.centroid[c];
  CHECK((moment / total(g.volume) - cfddem::core::Vec3(0.03, 0.02, 0.04)).norm() < 1e-14);
}

TEST_CASE("malformed polyMeshes are refused naming the file, the line and the rule", "[casemesh][openfoam][bad-input]") {
  SECTION("a missing case") {
    CHECK_THAT(error_of("/nonexistent/case"), Contains("--openfoam") && Contains("must be an OpenFOAM case"));
  }
  SECTION("a points file cut short") {
    const fs::path dir = scratch_copy("graded_bed");
    std::ifstream in(dir / "points");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::ofstream(dir / "points") << text.substr(0, text.size() / 2);
    CHECK_THAT(error_of(dir), Contains("points:") && Contains("came before the list was complete"));
  }
  SECTION("a face naming a point that does not exist") {
    const fs::path dir = scratch_copy("graded_bed");
    edit(dir / "faces", "4(1 14 40 27)", "4(9999 14 40 27)");
    CHECK_THAT(error_of(dir), Contains("faces") && Contains("must name one of the 494 points"));
  }
  SECTION("a file that is not an OpenFOAM file") {
    const fs::path dir = scratch_copy("graded_bed");
    std::ofstream(dir / "owner") << "id,x,y,z\n1,2,3,4\n";
    CHECK_THAT(error_of(dir), Contains("owner:1") && Contains("FoamFile header"));
  }
  SECTION("a list longer than its count") {
    const fs::path dir = scratch_copy("graded_bed");
    edit(dir / "neighbour", "\n402\n", "\n401\n");
    CHECK_THAT(error_of(dir), Contains("neighbour:") && Contains("more than the 401 the list says"));
  }
}
