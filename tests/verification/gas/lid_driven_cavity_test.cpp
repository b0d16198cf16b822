// Lid-driven cavity at Re = 100 against the centre-line velocities of
// U. Ghia, K. N. Ghia, C. T. Shin, "High-Re solutions for incompressible flow using the
// Navier-Stokes equations and a multigrid method", J. Comput. Phys. 48 (1982) 387-411,
// Table I (u along the vertical centre line) and Table II (v along the horizontal centre line),
// Re = 100 column, 129 x 129 grid. The cavity lies in the x-z plane (one slip cell in depth),
// the lid is the z_hi wall moving along +x.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_solver.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

struct TablePoint {
  double position;
  double velocity;
};

// Table I, Re = 100: (y, u) on x = 0.5 (walls excluded).
constexpr std::array<TablePoint, 15> kGhiaU{{{0.9766, 0.84123},
                                             {0.9688, 0.78871},
                                             {0.9609, 0.73722},
                                             {0.9531, 0.68717},
                                             {0.8516, 0.23151},
                                             {0.7344, 0.00332},
                                             {0.6172, -0.13641},
                                             {0.5000, -0.20581},
                                             {0.4531, -0.21090},
                                             {0.2813, -0.15662},
                                             {0.1719, -0.10150},
                                             {0.1016, -0.06434},
                                             {0.0703, -0.04775},
                                             {0.0625, -0.04192},
                                             {0.0547, -0.03717}}};
// Table II, Re = 100: (x, v) on y = 0.5 (walls excluded).
constexpr std::array<TablePoint, 15> kGhiaV{{{0.9688, -0.05906},
                                             {0.9609, -0.07391},
                                             {0.9531, -0.08864},
                                             {0.9453, -0.10313},
                                             {0.9063, -0.16914},
                                             {0.8594, -0.22445},
                                             {0.8047, -0.24533},
                                             {0.5000, 0.05454},
                                             {0.2344, 0.17527},
                                             {0.2266, 0.17507},
                                             {0.1563, 0.16077},
                                             {0.0938, 0.12317},
                                             {0.0781, 0.10890},
                                             {0.0703, 0.10091},
                                             {0.0625, 0.09233}}};

// Linear interpolation of samples at cell centres, with the wall value at both ends.
double profile_at(const std::vector<double>& centre_values, double lo_wall, double hi_wall, double s) {
  const int n = static_cast<int>(centre_values.size());
  const double h = 1.0 / n;
  std::vector<double> pos{0.0}, val{lo_wall};
  for (int i = 0; i < n; ++i) {
    pos.push_back((i + 0.5) * h);
    val.push_back(centre_values[i]);
  }
  pos.push_back(1.0);
  val.push_back(hi_wall);
  for (std::size_t i = 1; i < pos.size(); ++i)
    if (s <= pos[i]) return val[i - 1] + (val[i] - val[i - 1]) * (s - pos[i - 1]) / (pos[i] - pos[i - 1]);
  return hi_wall;
}

struct CavityError {
  double u_max, v_max;
  int iterations;
};

CavityError cavity(int n, const ConvectionScheme& scheme) {
  const grid::StructuredGrid grid({{0, 0, 0}, {1, 0.1, 1}}, {n, 1, n});
  GasProperties gas;
  gas.density = 1;
  gas.viscosity = 0.01;  // Re = U L rho / mu = 100
  gas.gravity.setZero();
  BoundarySet bc = BoundarySet::closed_box();
  bc.side(1, 0).kind = bc.side(1, 1).kind = SideKind::slip_wall;
  bc.side(2, 1).wall_velocity = {1, 0, 0};
  SimpleSettings settings;
  settings.residual_tolerance = 1e-7;
  settings.max_steady_iterations = 5000;
  GasSolver solver(grid, gas, bc, settings, scheme);
  const StepReport report = solver.solve_steady();
  REQUIRE(report.converged);
  const FaceLayout ux(grid.cells(), 0), uz(grid.cells(), 2);
  std::vector<double> u_centre_line(n), v_centre_line(n);
  for (int k = 0; k < n; ++k) u_centre_line[k] = solver.fields().velocity[0][ux.linear({n / 2, 0, k})];
  for (int i = 0; i < n; ++i) v_centre_line[i] = solver.fields().velocity[2][uz.linear({i, 0, n / 2})];
  CavityError e{0, 0, report.iterations};
  for (const auto& p : kGhiaU)
    e.u_max = std::max(e.u_max, std::abs(profile_at(u_centre_line, 0, 1, p.position) - p.velocity));
  for (const auto& p : kGhiaV)
    e.v_max = std::max(e.v_max, std::abs(profile_at(v_centre_line, 0, 0, p.position) - p.velocity));
  return e;
}

}  // namespace

TEST_CASE("lid-driven cavity at Re = 100 matches Ghia Ghia and Shin 1982", "[gas][verification]") {
  const CavityError quick = cavity(40, Quick{});
  const CavityError tvd = cavity(40, VanLeerTvd{});
  const CavityError upwind = cavity(40, FirstOrderUpwind{});
  std::printf(
      "cavity 40x40: QUICK max |u - u_Ghia| %.4f, |v - v_Ghia| %.4f (%d it); van Leer %.4f, %.4f (%d it); "
      "upwind %.4f, %.4f\n",
      quick.u_max, quick.v_max, quick.iterations, tvd.u_max, tvd.v_max, tvd.iterations, upwind.u_max, upwind.v_max);
  // Within 1 % of the lid velocity at every tabulated point for both second-order schemes ...
  CHECK(quick.u_max < 0.01);
  CHECK(quick.v_max < 0.01);
  CHECK(tvd.u_max < 0.01);
  CHECK(tvd.v_max < 0.01);
  // ... and clearly better than first-order upwind on the same grid (numerical diffusion).
  CHECK(quick.u_max < 0.5 * upwind.u_max);
  CHECK(tvd.u_max < 0.5 * upwind.u_max);
}
