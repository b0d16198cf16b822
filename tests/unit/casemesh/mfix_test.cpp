// MFiX projects: the keyword syntax MFiX reads, the stretched segments against their closed forms,
// each axis from uniform counts, listed widths and control points, the structured mesh's cells
// against their exact volumes, and the two fixture projects end to end.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <string>

#include "solver/core/input_error.hpp"
#include "studies/casemesh/cell_geometry.hpp"
#include "studies/casemesh/mfix_case.hpp"
#include "studies/casemesh/mfix_grid.hpp"
#include "studies/casemesh/structured_mesh.hpp"

using namespace cfddem;
using casemesh::MfixKeywords;
using Catch::Matchers::Contains;

namespace {

const std::string kFixtures = CFDDEM_MFIX_FIXTURES;

std::string error_of(const std::string& text) {
  try {
    const auto k = MfixKeywords::parse(text, "p.mfx");
    casemesh::mfix_case(k);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kBox = "x_max = 0.1\nimax = 5\ny_max = 0.5\njmax = 10\nz_max = 0.01\nkmax = 1\n";

}  // namespace

TEST_CASE("MFiX keywords: namelist values, repeats, indices, comments and several per line", "[casemesh][mfix]") {
  const auto k = MfixKeywords::parse("  Run_Name = 'a # b ! c'   # comment\n"
                                     "  IMAX = 4  JMAX = 7 ! two on a line\n"
                                     "  dx = 2*0.5, 0.25\n"
                                     "       0.75\n"
                                     "  ncx(2) = 3 4\n"
                                     "  ic_ep_s(2,1) = 0.6\n"
                                     "  d_p0 = 1.5D-3\n"
                                     "  no_k = .T.\n"
                                     "#!MFIX-GUI x = 1\n",
                                     "p.mfx");
  CHECK(k.text("run_name") == "a # b ! c");
  CHECK(k.integer("imax") == 4);
  CHECK(k.integer("jmax") == 7);
  CHECK(k.number("dx", {0}) == 0.5);
  CHECK(k.number("dx", {1}) == 0.5);
  CHECK(k.number("dx", {2}) == 0.25);
  CHECK(k.number("dx", {3}) == 0.75);  // the continued line
  CHECK(k.indices("dx").size() == 4);
  CHECK(k.integer("ncx", {2}) == 3);
  CHECK(k.integer("ncx", {3}) == 4);
  CHECK(k.number("ic_ep_s", {2, 1}) == 0.6);
  CHECK(k.number("d_p0", {1}) == 1.5e-3);  // `key = v` is key(1) for a 1-based array
  CHECK(k.logical("no_k") == true);
  CHECK_FALSE(k.has("x"));
  CHECK(k.where("jmax") == "p.mfx:2 jmax");
  CHECK_THROWS_WITH(k.number("run_name"), Contains("p.mfx:1 run_name: 'a # b ! c' must be a number"));
  CHECK_THROWS_WITH(MfixKeywords::parse("imax = 4\n  what is this\n", "p.mfx"), Contains("what is this"));
  CHECK_THROWS_WITH(MfixKeywords::parse("imax(a) = 4\n", "p.mfx"), Contains("p.mfx:1 imax"));
  // Sections, reaction blocks and closing thermochemical data (as MFiX's own tutorials have them).
  const auto more = MfixKeywords::parse("spx_dt(1:3) = 0.1 0.2\n@(RXNS)\n  r1 { chem_eq = 'A --> B' }\n@(END)\n"
                                        "dt = 1e-3\nTHERMO DATA\nA  0 0 0\n",
                                        "p.mfx");
  CHECK(more.number("spx_dt", {2}) == 0.2);
  CHECK_FALSE(more.number("spx_dt", {3}));
  CHECK(more.number("dt") == 1e-3);
  CHECK_FALSE(more.has("a"));
  CHECK_THROWS_WITH(MfixKeywords::parse("spx_dt(1:2) = 1 2 3\n", "p.mfx"), Contains("has room for 2 values, not 3"));
}

TEST_CASE("a stretched segment is the geometric series of its expansion ratio", "[casemesh][mfix]") {
  for (const double er : {0.25, 0.5, 1.0, 3.0}) {
    const auto w = casemesh::segment_widths(0.02, 5, er);
    REQUIRE(w.size() == 5);
    CHECK(std::accumulate(w.begin(), w.end(), 0.0) == Approx(0.02).epsilon(1e-14));
    CHECK(w.back() / w.front() == Approx(er).epsilon(1e-13));
    for (std::size_t i = 1; i + 1 < w.size(); ++i) CHECK(w[i + 1] / w[i] == Approx(w[1] / w[0]).epsilon(1e-13));
  }
  // First width 0.005 in 0.02 m of 3 cells: 1 + r + r^2 = 4, r = (sqrt(13) - 1) / 2.
  CHECK(casemesh::ratio_for_first_width(0.02, 3, 0.005) == Approx((std::sqrt(13.0) - 1) / 2).epsilon(1e-12));
  CHECK(casemesh::ratio_for_first_width(0.02, 4, 0.005) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("an MFiX axis from counts, listed widths or control points, and its errors", "[casemesh][mfix]") {
  const auto uniform = casemesh::mfix_axis(MfixKeywords::parse("x_min = -0.05\nx_max = 0.05\nimax = 4\n", "p"), 'x');
  CHECK(uniform.widths == std::vector<double>(4, 0.025));
  CHECK(uniform.lower == -0.05);
  const auto listed = casemesh::mfix_axis(MfixKeywords::parse("dy = 3*0.1 0.2\njmax = 4\n", "p"), 'y');
  CHECK(listed.widths == std::vector<double>{0.1, 0.1, 0.1, 0.2});
  CHECK(listed.upper() == Approx(0.5));
  // MFiX's check_axis.f: any two of length, count and widths; one width repeats; 1 % slack.
  const auto parse_x = [](const std::string& t) { return casemesh::mfix_axis(MfixKeywords::parse(t, "p"), 'x'); };
  CHECK(parse_x("dx(0) = 0.01\nimax = 10\n").widths == std::vector<double>(10, 0.01));
  CHECK(parse_x("dx(0) = 0.01\nxlength = 0.1\n").widths.size() == 10);
  CHECK(parse_x("dx = 10*0.01\nx_max = 0.1009\n").widths.size() == 10);
  CHECK_THROWS_WITH(parse_x("dx = 10*0.01\nx_max = 0.102\n"), Contains("p:2 x_max: '0.102' disagrees with the sum"));
  CHECK_THROWS_WITH(parse_x("dx = 3*0.01\n"), Contains("MFiX needs two of x_max, imax and dx"));
  // A 2-D project's depth: dz(1) (as MFiX reads it), else z_max - z_min.
  const auto flat = casemesh::mfix_axis(MfixKeywords::parse("no_k = .true.\ndz(1) = 0.004\n", "p"), 'z');
  CHECK(flat.widths == std::vector<double>{0.004});
  CHECK_THROWS_WITH(casemesh::mfix_axis(MfixKeywords::parse("no_k = .true.\nkmax = 3\n", "p"), 'z'),
                    Contains("p:2 kmax: '3' must be 1 (or absent) when no_k = .True."));
  // Segment 2 ends 4 mm wide; segment 3 (last_dx < 0) ends as wide as... nothing: it keeps erx.
  const auto cp = casemesh::mfix_axis(
      MfixKeywords::parse("x_max = 0.1\nimax = 6\ncpx(0) = 0.04\ncpx(1) = 0.1\nncx(1) = 2\nncx(2) = 4\n"
                          "last_dx(2) = 0.01\n",
                          "p"),
      'x');
  REQUIRE(cp.widths.size() == 6);
  CHECK(cp.widths[0] == Approx(0.02));
  CHECK(cp.widths[5] == Approx(0.01).epsilon(1e-12));
  CHECK(cp.upper() == Approx(0.1).epsilon(1e-14));

  CHECK_THAT(error_of(std::string(kBox) + "imax = 6\ndx = 5*0.02\n"), Contains("p.mfx:7 imax: '6' disagrees with the 5 widths"));
  CHECK_THAT(error_of("x_max = 0.1\ncpx = 0.05 0.09\nncx = 2 2\ny_max = 1\njmax = 1\nz_max = 1\nkmax = 1\n"),
             Contains("p.mfx:1 x_max: '0.1' disagrees with the last control point, 0.09 m"));
  CHECK_THAT(error_of("x_max = 0.1\ncpx = 0.05 0.1\nncx = 2 1\n"), Contains("p.mfx:3 ncx(2): '1' must be 2 to 100000 cells"));
  CHECK_THAT(error_of("imax = 3\n"), Contains("p.mfx x_max: '' is required: MFiX needs two of x_max, imax and dx"));
  CHECK_THAT(error_of(std::string(kBox) + "coordinates = 'CYLINDRICAL'\n"), Contains("coordinates: 'CYLINDRICAL' is not read"));
  CHECK_THAT(error_of(std::string(kBox) + "mmax = 1\nsolids_model(1) = 'DEM'\n"), Contains("p.mfx d_p0(1): '' must be"));
}

TEST_CASE("a structured mesh's cells are boxes of the exact volumes, closed and outward", "[casemesh][mfix]") {
  const std::array<std::vector<double>, 3> nodes{std::vector<double>{0, 0.1, 0.3}, std::vector<double>{-0.01, 0.01},
                                                 std::vector<double>{0, 0.2, 0.5, 0.6}};
  const auto m = casemesh::structured_mesh(nodes, "test");
  CHECK(m.cell_count == 6);
  CHECK(m.points.size() == 3 * 2 * 4);
  CHECK(m.neighbour.size() == 1 * 3 + 0 + 2 * 2);  // x-faces 1 per row of 3 layers, z-faces 2 per column of 2
  CHECK(m.face_count() == m.neighbour.size() + 2 * (1 * 3) + 2 * (2 * 3) + 2 * (2 * 1));
  const auto g = casemesh::cell_geometry(m);  // throws on an inside-out cell
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 2; ++i) {
      const auto c = static_cast<std::size_t>(i + 2 * k);
      const double dx = nodes[0][i + 1] - nodes[0][i], dz = nodes[2][k + 1] - nodes[2][k];
      CHECK(g.volume[c] == Approx(dx * 0.02 * dz).epsilon(1e-13));
      CHECK(g.centroid[c][0] == Approx(nodes[0][i] + dx / 2));
      CHECK(g.centroid[c][2] == Approx(nodes[2][k] + dz / 2));
    }
}

TEST_CASE("the 2-D bubbling bed project: 675 cells one particle deep, y up", "[casemesh][mfix]") {
  const auto c = casemesh::read_mfix_case(kFixtures + "/bubbling_bed_2d.mfx");
  CHECK(c.mesh.cell_count == 15 * 45);
  CHECK(c.axes == "MFiX x, z, y as x, y, z (gravity along y)");
  const auto g = casemesh::cell_geometry(c.mesh);
  CHECK(g.volume.front() == Approx(0.01 * 0.004 * 0.02).epsilon(1e-12));
  CHECK(g.upper.back()[2] == Approx(0.9));   // MFiX's y is the height
  CHECK(g.upper.back()[1] == Approx(0.004)); // and its z the depth
  REQUIRE(c.solids.size() == 1);
  CHECK(c.solids[0].model == "DEM");
  CHECK(c.solids[0].parcel == 4e-3);
  CHECK(c.notes.empty());
}

TEST_CASE("the stretched 3-D project: control points, listed heights, z up, a CGP and a TFM phase", "[casemesh][mfix]") {
  const auto k = MfixKeywords::read(kFixtures + "/stretched_bed_3d.mfx");
  const auto x = casemesh::mfix_axis(k, 'x');
  REQUIRE(x.widths.size() == 19);
  const double r1 = std::cbrt(0.5);
  CHECK(x.widths[0] == Approx(0.02 * (1 - r1) / (1 - std::pow(r1, 4))).epsilon(1e-13));
  CHECK(x.widths[3] / x.widths[0] == Approx(0.5).epsilon(1e-13));
  for (std::size_t i = 4; i < 16; ++i) CHECK(x.widths[i] == Approx(0.005).epsilon(1e-13));
  const double r3 = (std::sqrt(13.0) - 1) / 2;  // first 5 mm (segment 2's last) in 20 mm of 3 cells
  CHECK(x.widths[16] == Approx(0.005).epsilon(1e-12));
  CHECK(x.widths[18] == Approx(0.005 * r3 * r3).epsilon(1e-11));
  CHECK(x.upper() == Approx(0.1).epsilon(1e-13));
  const auto c = casemesh::mfix_case(k);
  CHECK(c.mesh.cell_count == 19 * 3 * 15);
  CHECK(c.axes == "MFiX x, y, z as x, y, z (gravity along z)");
  const auto g = casemesh::cell_geometry(c.mesh);
  CHECK(std::accumulate(g.volume.begin(), g.volume.end(), 0.0) == Approx(0.1 * 0.03 * 0.2).epsilon(1e-12));
  REQUIRE(c.solids.size() == 1);
  CHECK(c.solids[0].parcel == Approx(2e-3).epsilon(1e-14));  // 1 mm x 8^(1/3)
  REQUIRE(c.notes.size() == 1);
  CHECK_THAT(c.notes[0], Contains("solids phase 2 is TFM"));
}
