// The momentum assembly that shares each face's convective terms between its two nodes
// (momentum_faces.hpp) against the one that computes them at every node: the same bytes in every
// coefficient, right-hand side, SIMPLE d and residual sum, for every scheme, on grids one to four
// cells deep, with an outlet or closed, with fluxes that are exactly +0 or -0 on some faces (the
// case where the two nodes of a face would pick different far-upwind nodes).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/momentum_assembly.hpp"

using namespace cfddem;
using namespace cfddem::gas;

namespace {

bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Case {
  GasFields fields;
  InterphaseSource source;
  std::vector<Real> speed;
};

// Velocities and fluxes of both signs, a fifth of the fluxes exactly +-0.
Case random_case(const grid::StructuredGrid& g, unsigned seed, bool with_source) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Case c;
  GasFields& f = c.fields;
  const std::size_t cells = g.cell_count();
  f.pressure.resize(cells);
  f.void_fraction.resize(cells);
  f.void_fraction_old.resize(cells);
  c.speed.resize(cells);
  for (std::size_t n = 0; n < cells; ++n) {
    f.pressure[n] = 3000 + 100 * u(rng);
    f.void_fraction[n] = 0.7 + 0.29 * u(rng);
    f.void_fraction_old[n] = f.void_fraction[n] + 0.01 * u(rng);
    c.speed[n] = 1 + u(rng);
  }
  if (with_source) {
    c.source.implicit_coefficient.resize(cells);
    for (std::size_t n = 0; n < cells; ++n) c.source.implicit_coefficient[n] = 1e4 * (1 + u(rng));
    for (auto& force : c.source.explicit_force) {
      force.resize(cells);
      for (Real& v : force) v = 1e4 * u(rng);
    }
  }
  for (int a = 0; a < 3; ++a) {
    const FaceLayout layout(g.cells(), a);
    for (auto* field : {&f.velocity[a], &f.velocity_old[a], &f.mass_flux[a], &f.pressure_coefficient[a]})
      field->assign(layout.size, 0.0);
    for (std::size_t n = 0; n < layout.size; ++n) {
      f.velocity[a][n] = u(rng) + (a == 2 ? 1.5 : 0);
      f.velocity_old[a][n] = f.velocity[a][n] + 0.1 * u(rng);
      const double draw = u(rng);
      f.mass_flux[a][n] = std::abs(draw) < 0.2 ? (draw < 0 ? -0.0 : 0.0) : 1e-5 * draw;
    }
  }
  return c;
}

// Assembles every axis both ways; the number of values whose bytes differ.
long differences(const grid::StructuredGrid& g, const BoundarySet& bc, const ConvectionScheme& scheme, bool simplec,
                 bool with_source, unsigned seed) {
  const Case c = random_case(g, seed, with_source);
  const GasProperties gas;
  const MomentumProblem problem{g, gas, bc, c.source, 1e4, 0.7, simplec, c.speed, 0.01};
  long differ = 0;
  for (int a = 0; a < 3; ++a) {
    const Index3 dims = FaceLayout(g.cells(), a).dims;
    GasFields by_faces = c.fields, by_nodes = c.fields;
    StencilSystem faces(dims), nodes(dims);
    const ScaledResidual r_faces = assemble_momentum(problem, scheme, a, by_faces, faces);
    const ScaledResidual r_nodes = detail::assemble_momentum_node_by_node(problem, scheme, a, by_nodes, nodes);
    differ += !same_bytes(r_faces.absolute, r_nodes.absolute) + !same_bytes(r_faces.scale, r_nodes.scale);
    for (std::size_t n = 0; n < faces.size(); ++n) {
      differ += !same_bytes(faces.diagonal[n], nodes.diagonal[n]);
      differ += !same_bytes(faces.rhs[static_cast<Eigen::Index>(n)], nodes.rhs[static_cast<Eigen::Index>(n)]);
      differ += !same_bytes(by_faces.pressure_coefficient[a][n], by_nodes.pressure_coefficient[a][n]);
      for (int s = 0; s < 6; ++s) differ += !same_bytes(faces.neighbour[s][n], nodes.neighbour[s][n]);
    }
  }
  return differ;
}

}  // namespace

TEST_CASE("face-shared momentum terms give the node-by-node assembly's bytes", "[gas][momentum]") {
  BoundarySet lid = BoundarySet::closed_box();
  lid.sides[gas::kTop].wall_velocity = Vec3(0.3, 0, 0);
  const std::vector<std::pair<std::string, BoundarySet>> boundaries{
      {"bed, no-slip sides", BoundarySet::fluidised_bed(0.9, false)},
      {"bed, slip front and back", BoundarySet::fluidised_bed(0.9, true)},
      {"closed box with a moving lid", lid}};
  const std::vector<Index3> grids{{7, 1, 9}, {6, 2, 8}, {5, 4, 7}, {1, 3, 6}, {3, 3, 3}};
  unsigned seed = 1;
  for (const Index3& cells : grids) {
    const grid::StructuredGrid g({{0, 0, 0}, {0.03, 0.02, 0.1}}, cells);
    for (const auto& [name, bc] : boundaries)
      for (const std::string& scheme : convection_scheme_names())
        for (const bool simplec : {false, true})
          for (const bool with_source : {false, true}) {
            INFO(cells[0] << "x" << cells[1] << "x" << cells[2] << ", " << name << ", " << scheme
                          << (simplec ? ", SIMPLEC" : ", SIMPLE") << (with_source ? ", with particles" : ""));
            CHECK(differences(g, bc, convection_scheme_named(scheme.c_str()), simplec, with_source, seed++) == 0);
          }
  }
}

TEST_CASE("face-shared momentum terms agree on a grid large enough to be shared among threads", "[gas][momentum]") {
  // 30 x 3 x 200 cells: each layout has over kParallelMinimumNodes nodes, so the faces and nodes
  // are filled by all threads.
  const grid::StructuredGrid g({{0, 0, 0}, {0.09, 0.008, 0.5}}, {30, 3, 200});
  CHECK(differences(g, BoundarySet::fluidised_bed(0.9, true), Quick{}, true, true, 99) == 0);
}
