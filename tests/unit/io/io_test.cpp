#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/core/csv.hpp"
#include "solver/io/series_writer.hpp"
#include "solver/io/vtk_legacy.hpp"

using namespace cfddem;
namespace fs = std::filesystem;

namespace {
fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("cfddem-io-" + name); }
std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}
}  // namespace

TEST_CASE("series rows round-trip exactly", "[io][series]") {
  const auto path = temp("series.csv");
  {
    io::SeriesWriter w(path, {"t", "p_0.005", "eps, min"});
    w.append({0.1, 509.123456789012345, 0.1423});
    w.append({0.2, 1.0 / 3.0, 1e-300});
    CHECK_THROWS_AS(w.append({1.0}), std::invalid_argument);
  }
  const auto lines = lines_of(path);
  REQUIRE(lines.size() == 3);
  CHECK(lines[0] == "t,p_0.005,\"eps, min\"");
  const auto row = core::split_csv_record(lines[2], "x");
  CHECK(std::stod(row[1]) == 1.0 / 3.0);
  CHECK(std::stod(row[2]) == 1e-300);
  fs::remove(path);
}

TEST_CASE("particle snapshots are legacy VTK polydata with one entry per particle", "[io][vtk]") {
  const auto path = temp("particles.vtk");
  const std::vector<core::Vec3> x{{0, 0, 0}, {0.001, 0.002, 0.003}};
  const std::vector<core::Real> r{7.725e-4, 7.725e-4};
  const std::vector<core::Vec3> v{{0, 0, -1}, {1, 0, 0}};
  io::write_particles_vtk(path, x, {{"radius", &r}}, {{"velocity", &v}});
  const auto lines = lines_of(path);
  CHECK(lines[0] == "# vtk DataFile Version 4.2");
  CHECK(lines[3] == "DATASET POLYDATA");
  CHECK(lines[4] == "POINTS 2 double");
  CHECK(lines[6] == "0.001 0.002 0.003");
  CHECK(lines[7] == "VERTICES 2 4");
  CHECK(lines[10] == "POINT_DATA 2");
  CHECK(lines[11] == "SCALARS radius double 1");
  CHECK(lines.back() == "1 0 0");
  const std::vector<core::Real> wrong{1.0};
  CHECK_THROWS_AS(io::write_particles_vtk(path, x, {{"radius", &wrong}}, {}), std::invalid_argument);
  fs::remove(path);
}

TEST_CASE("gas fields are structured points with cell data", "[io][vtk]") {
  const auto path = temp("fields.vtk");
  const grid::StructuredGrid g({{0, 0, 0}, {0.09, 0.008, 0.5}}, {9, 1, 50});
  std::vector<core::Real> eps(g.cell_count());
  for (std::size_t i = 0; i < eps.size(); ++i) eps[i] = 0.4 + 1e-3 * static_cast<double>(i);
  io::write_grid_vtk(path, g, {{"void_fraction", &eps}}, {});
  const auto lines = lines_of(path);
  CHECK(lines[4] == "DIMENSIONS 10 2 51");
  CHECK(lines[6] == "SPACING 0.01 0.008 0.01");
  CHECK(lines[7] == "CELL_DATA 450");
  CHECK(lines.size() == 10 + 450);
  CHECK(std::stod(lines.back()) == Approx(0.4 + 0.449));
  fs::remove(path);
}
