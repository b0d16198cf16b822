// Times assemble_momentum alone on random bubbling-like fields (fluxes of both signs, source on) and
// fingerprints what it writes (FNV-1a over the bytes of every coefficient, right-hand side, SIMPLE d
// and residual sum): two builds that assemble alike print the same hashes. Not part of the build;
// see README.md for the command.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include "solver/gas/momentum_assembly.hpp"
#include "solver/gas/face_layout.hpp"
#include "solver/gas/residual_norm.hpp"
using namespace cfddem;
using namespace cfddem::gas;
static unsigned long long mix(unsigned long long h, double v) { unsigned long long b; std::memcpy(&b, &v, 8); h ^= b; h *= 1099511628211ULL; return h; }
int main(int argc, char** argv) {
  Index3 cells{atoi(argv[1]), atoi(argv[2]), atoi(argv[3])};
  int reps = argc > 4 ? atoi(argv[4]) : 50;
  grid::Box box{Vec3(0, 0, 0), Vec3(0.09, 0.008, 0.5)};
  grid::StructuredGrid g(box, cells);
  BoundarySet bc;
  for (auto& s : bc.sides) s.kind = SideKind::no_slip_wall;
  bc.sides[kFront].kind = SideKind::slip_wall; bc.sides[kBack].kind = SideKind::slip_wall;
  bc.sides[kBottom].kind = SideKind::velocity_inlet; bc.sides[kBottom].superficial_velocity = 0.9;
  bc.sides[kTop].kind = SideKind::pressure_outlet;
  std::mt19937_64 rng(7); std::uniform_real_distribution<double> U(-1, 1);
  const std::size_t nc = g.cell_count();
  GasFields f; InterphaseSource src;
  f.pressure.resize(nc); f.void_fraction.resize(nc); f.void_fraction_old.resize(nc); src.implicit_coefficient.resize(nc);
  for (int a = 0; a < 3; ++a) src.explicit_force[a].resize(nc);
  std::vector<Real> speed(nc);
  for (std::size_t n = 0; n < nc; ++n) { f.pressure[n] = 3000 + 100 * U(rng); f.void_fraction[n] = 0.7 + 0.29 * U(rng); f.void_fraction_old[n] = f.void_fraction[n] + 0.01 * U(rng);
    src.implicit_coefficient[n] = 1e4 * (1 + U(rng)); for (int a = 0; a < 3; ++a) src.explicit_force[a][n] = 1e4 * U(rng); speed[n] = 1 + U(rng); }
  for (int a = 0; a < 3; ++a) { FaceLayout l(cells, a); f.velocity[a].resize(l.size); f.velocity_old[a].resize(l.size); f.mass_flux[a].resize(l.size); f.pressure_coefficient[a].resize(l.size);
    for (std::size_t n = 0; n < l.size; ++n) { f.velocity[a][n] = U(rng) + (a == 2 ? 1.5 : 0); f.velocity_old[a][n] = f.velocity[a][n] + 0.1 * U(rng); f.mass_flux[a][n] = 1e-5 * (U(rng) + (a == 2 ? 1 : 0)); } }
  GasProperties gas;
  const char* names[] = {"upwind", "quick", "van_leer"};
  for (int s = 0; s < 3; ++s) {
    ConvectionScheme scheme = convection_scheme_named(names[s]);
    for (int simplec = 0; simplec < 2; ++simplec) {
      MomentumProblem p{g, gas, bc, src, 1e4, 0.7, simplec == 1, speed, 0.01};
      unsigned long long h = 1469598103934665603ULL; double best_total = 0;
      std::vector<double> times;
      for (int r = 0; r < reps; ++r) {
        double t = 0;
        for (int a = 0; a < 3; ++a) {
          StencilSystem sys(FaceLayout(cells, a).dims);
          auto t0 = std::chrono::steady_clock::now();
          ScaledResidual res = assemble_momentum(p, scheme, a, f, sys);
          t += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          if (r == 0) { h = mix(h, res.absolute); h = mix(h, res.scale);
            for (std::size_t n = 0; n < sys.size(); ++n) { h = mix(h, sys.diagonal[n]); h = mix(h, sys.rhs[n]); h = mix(h, f.pressure_coefficient[a][n]); for (int k = 0; k < 6; ++k) h = mix(h, sys.neighbour[k][n]); } }
        }
        times.push_back(t);
      }
      std::sort(times.begin(), times.end());
      printf("{\"scheme\":\"%s\",\"simplec\":%d,\"cells\":%zu,\"ms_3axes_median\":%.4f,\"ns_per_node\":%.2f,\"hash\":\"%016llx\"}\n", names[s], simplec, nc, 1e3 * times[reps / 2], 1e9 * times[reps/2] / (3.0 * nc), h);
    }
  }
}
