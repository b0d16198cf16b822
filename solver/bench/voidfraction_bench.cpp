// cfddem-bench voidfraction: cost per particle and eps error against the exact method for
// every void-fraction method on a random dense packing of the reference bed (17,560
// spheres of 1.545 mm in 90 x 8 x 500 mm, seed Table 2), at the seed's cell ratios.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "solver/bench/benches.hpp"
#include "solver/bench/measure.hpp"
#include "solver/void_fraction/particle_mapper.hpp"
#include "solver/void_fraction/random_packing.hpp"
#include "solver/void_fraction/void_fraction_field.hpp"

namespace cfddem::bench {
namespace {

namespace vf = void_fraction;
using core::Real;

struct Options {
  bool json = false;
  int threads = 0;
  int repeats = 7;
  std::size_t particles = 17560;
  double packed_height = 0.085;
  std::uint64_t seed = 1;
  std::vector<std::string> methods{"pcm", "exact", "satellite", "kernel"};
  std::vector<double> ratios{1.29, 1.63, 2.38, 3.82, 7.41};
};

// Pseudo-2-D grid as in the seed's runs: one cell across the 8 mm depth and near-square
// cells in x-z, the cell counts chosen so that S_c = (dx dy dz)^(1/3) (seed Eq. 14) comes
// closest to ratio * d_p, a 1 % departure from square cells costing as much as 0.01 %
// in S_c (so 2.38 gives the seed-like 36 x 1 x 200 with 2.5 mm cells).
grid::StructuredGrid bed_grid(const grid::Box& box, double ratio, double dp) {
  const core::Vec3 l = box.extent();
  const double target = ratio * dp, area = std::pow(target, 3) / l[1];  // dx dz
  core::Index3 best{1, 1, 1};
  double best_score = 1e300;
  for (int nx = 1; nx <= static_cast<int>(l[0] / std::sqrt(area) * 1.5) + 1; ++nx) {
    const double dx = l[0] / nx;
    const int nz = std::max(1, static_cast<int>(std::lround(l[2] * dx / area)));
    const double dz = l[2] / nz, aspect = dx / dz;
    const double score = std::abs(std::log(std::cbrt(dx * l[1] * dz) / target)) + 0.01 * std::abs(std::log(aspect));
    if (aspect >= 0.8 && aspect <= 1.25 && score < best_score) {
      best_score = score;
      best = {nx, 1, nz};
    }
  }
  return grid::StructuredGrid(box, best);
}

struct Errors {
  double mean_abs = 0, max_abs = 0;
};

// Mean over the cells of the packed region (centre below the packing height), maximum over all.
Errors eps_errors(const grid::StructuredGrid& g, const std::vector<Real>& eps, const std::vector<Real>& exact,
                  double packed_height) {
  Errors e;
  std::size_t packed = 0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    const double d = std::abs(eps[c] - exact[c]);
    e.max_abs = std::max(e.max_abs, d);
    if (g.cell_centre(g.ijk(c))[2] < packed_height) {
      e.mean_abs += d;
      ++packed;
    }
  }
  e.mean_abs /= static_cast<double>(std::max<std::size_t>(packed, 1));
  return e;
}

void run(const Options& o) {
  const double dp = 1.545e-3;
  const grid::Box bed{{0, 0, 0}, {0.090, 0.008, 0.500}};
  vf::PackingSpec spec;
  spec.region = grid::Box{bed.lo, {bed.hi[0], bed.hi[1], o.packed_height}};
  spec.radius = dp / 2;
  spec.count = o.particles;
  spec.seed = o.seed;
  const vf::Packing packing = vf::random_packing(spec);
  std::cerr << fmt::format("packing: {} spheres in 90 x 8 x {:.1f} mm, solid fraction {:.3f}, max overlap {:.2e} d_p "
                           "after {} sweeps ({})\n",
                           o.particles, o.packed_height * 1e3, packing.solid_fraction, packing.max_overlap,
                           packing.sweeps, packing.converged ? "converged" : "NOT converged");
  const std::vector<Real> radii(packing.centres.size(), dp / 2);
  const vf::ParticleSet particles{packing.centres, radii};
#ifdef _OPENMP
  const int all_threads = o.threads > 0 ? o.threads : omp_get_max_threads();
#else
  const int all_threads = 1;
#endif
  std::vector<int> thread_counts{1};
  if (all_threads > 1) thread_counts.push_back(all_threads);
  std::vector<vf::Method> methods;
  for (const auto& name : o.methods) methods.push_back(vf::method_from_name(name, "--methods"));

  nlohmann::json records = nlohmann::json::array();
  if (!o.json)
    std::cout << fmt::format("{:>9} {:>9} {:>10} {:>8} {:>12} {:>14} {:>14} {:>10} {:>8}\n", "method", "S_c/d_p",
                             "grid", "threads", "ns/particle", "mean|d eps|", "max|d eps|", "min eps", "cells/p");
  for (double ratio : o.ratios) {
    const grid::StructuredGrid g = bed_grid(bed, ratio, dp);
    vf::CellWeights weights;
    vf::VoidFractionField exact, field;
    vf::ParticleMapper reference(1);
    reference.map(vf::ExactOverlap{}, g, particles, weights);
    vf::assemble_void_fraction(g, weights, {}, exact);
    for (const auto& method : methods) {
      for (int threads : thread_counts) {
        vf::ParticleMapper mapper(threads);
        const Timing t = time_median(
            [&] {
              mapper.map(method, g, particles, weights);
              vf::assemble_void_fraction(g, weights, {}, field);
            },
            o.repeats);
        const Errors e = eps_errors(g, field.eps, exact.eps, o.packed_height);
        const double ns = t.median / static_cast<double>(particles.size()) * 1e9;
        const double per_particle = static_cast<double>(weights.cells.size()) / static_cast<double>(particles.size());
        const std::string cells = fmt::format("{}x{}x{}", g.cells(0), g.cells(1), g.cells(2));
        const double actual_ratio = g.effective_cell_size() / dp;
        records.push_back({{"method", vf::method_name(method)}, {"cell_to_particle", actual_ratio},
                           {"cell_to_particle_nominal", ratio}, {"grid", cells}, {"threads", threads},
                           {"ns_per_particle", ns}, {"mean_abs_error", e.mean_abs}, {"max_abs_error", e.max_abs},
                           {"min_void_fraction", field.min_eps_unclamped}, {"cells_per_particle", per_particle},
                           {"repeats", o.repeats}, {"particles", particles.size()},
                           {"bed_solid_fraction", packing.solid_fraction}, {"bed_height_m", o.packed_height}});
        if (!o.json)
          std::cout << fmt::format("{:>9} {:>9.3f} {:>10} {:>8} {:>12.1f} {:>14.4e} {:>14.4e} {:>10.4f} {:>8.2f}\n",
                                   vf::method_name(method), actual_ratio, cells, threads, ns, e.mean_abs, e.max_abs,
                                   field.min_eps_unclamped, per_particle);
      }
    }
  }
  if (o.json) std::cout << records.dump(2) << "\n";
}

void setup(CLI::App& sub) {
  auto o = std::make_shared<Options>();
  sub.add_flag("--json", o->json, "print a JSON list of records");
  sub.add_option("--threads", o->threads, "threads of the all-threads runs (default: OpenMP's)")->check(CLI::Range(1, 1024));
  sub.add_option("--repeats", o->repeats, "timed runs per figure (median reported)")->check(CLI::Range(1, 1000));
  sub.add_option("--particles", o->particles, "spheres in the packing")->check(CLI::Range(1, 10000000));
  sub.add_option("--packed-height", o->packed_height, "height of the packed region [m]")->check(CLI::Range(0.005, 0.5));
  sub.add_option("--seed", o->seed, "random seed of the packing");
  sub.add_option("--methods", o->methods, "methods to measure (pcm, exact, satellite, kernel)");
  sub.add_option("--ratios", o->ratios, "nominal S_c/d_p of the grids")->check(CLI::Range(0.1, 100.0));
  sub.callback([o] { run(*o); });
}

}  // namespace

void add_voidfraction_bench(CLI::App& app) {
  setup(*app.add_subcommand("voidfraction", "void-fraction methods: ns/particle and eps error against exact"));
}

}  // namespace cfddem::bench
