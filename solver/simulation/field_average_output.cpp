#include "solver/simulation/field_average_output.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"
#include "solver/interpolation/trilinear.hpp"
#include "solver/io/vtk_legacy.hpp"
#include "solver/simulation/probe_points.hpp"

namespace cfddem::simulation {

namespace fs = std::filesystem;
using core::Real;
using core::Vec3;
using nlohmann::json;

namespace {

std::vector<Real> root(const std::vector<Real>& variance) {
  std::vector<Real> out(variance.size());
  for (std::size_t n = 0; n < out.size(); ++n) out[n] = std::sqrt(variance[n]);
  return out;
}

std::vector<Vec3> root(const std::vector<Vec3>& variance) {
  std::vector<Vec3> out(variance.size());
  for (std::size_t n = 0; n < out.size(); ++n) out[n] = variance[n].cwiseSqrt();
  return out;
}

std::string g(Real x) { return fmt::format("{:.9g}", x); }
std::string g3(const Vec3& v) { return fmt::format("{:.9g},{:.9g},{:.9g}", v[0], v[1], v[2]); }

const char* kColumns =
    "void_fraction_mean,void_fraction_sd,pressure_mean,pressure_sd,gas_u_mean,gas_v_mean,gas_w_mean,gas_u_sd,gas_v_sd,"
    "gas_w_sd,solids_volume_fraction,particle_u_mean,particle_v_mean,particle_w_mean,particle_u_rms,particle_v_rms,"
    "particle_w_rms,solids_flux_x,solids_flux_y,solids_flux_z";

std::string fields_row(Real eps, Real eps_sd, Real p, Real p_sd, const Vec3& u, const Vec3& u_sd, Real solids, const Vec3& v,
                       const Vec3& v_rms, const Vec3& flux) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{}", g(eps), g(eps_sd), g(p), g(p_sd), g3(u), g3(u_sd), g(solids), g3(v),
                     g3(v_rms), g3(flux));
}

void write_cells_csv(const fs::path& file, const grid::StructuredGrid& grid, const probes::AveragedFields& a) {
  const auto eps_sd = root(a.void_fraction_variance), p_sd = root(a.pressure_variance);
  const auto u_sd = root(a.gas_velocity_variance), v_rms = root(a.particle_velocity_variance);
  std::string text = std::string("i,j,k,x,y,z,") + kColumns + "\n";
  for (std::size_t n = 0; n < grid.cell_count(); ++n) {
    const auto c = grid.ijk(n);
    text += fmt::format("{},{},{},{},{}\n", c[0], c[1], c[2], g3(grid.cell_centre(c)),
                        fields_row(a.void_fraction_mean[n], eps_sd[n], a.pressure_mean[n], p_sd[n], a.gas_velocity_mean[n],
                                   u_sd[n], a.solids_volume_fraction[n], a.particle_velocity_mean[n], v_rms[n],
                                   a.solids_flux_mean[n]));
  }
  core::write_file_atomically(file, text);
}

// At a point, the cell averages interpolated trilinearly between cell centres (as the coupling's
// trilinear scheme samples the gas); the particles' mean and RMS from the interpolated
// solids-volume-weighted sums, so that cells without particles weigh nothing.
class PointSampler {
 public:
  PointSampler(const grid::StructuredGrid& grid, const probes::AveragedFields& a)
      : grid_(grid), a_(a), solids_v_(grid.cell_count()), solids_v2_(grid.cell_count()) {
    for (std::size_t n = 0; n < grid.cell_count(); ++n) {
      const Vec3& v = a.particle_velocity_mean[n];
      solids_v_[n] = a.solids_volume_fraction[n] * v;
      solids_v2_[n] = a.solids_volume_fraction[n] * (a.particle_velocity_variance[n] + v.cwiseProduct(v));
    }
  }

  // The kColumns of one CSV row at x.
  std::string row(const Vec3& x) const {
    const Real solids = at_.at(grid_, a_.solids_volume_fraction, x);
    Vec3 v = Vec3::Zero(), v_rms = Vec3::Zero();
    if (solids > 0) {
      v = at_.at(grid_, solids_v_, x) / solids;
      v_rms = (at_.at(grid_, solids_v2_, x) / solids - v.cwiseProduct(v)).cwiseMax(0.0).cwiseSqrt();
    }
    const Vec3 u_sd = at_.at(grid_, a_.gas_velocity_variance, x).cwiseMax(0.0).cwiseSqrt();
    return fields_row(at_.at(grid_, a_.void_fraction_mean, x), std::sqrt(std::max(0.0, at_.at(grid_, a_.void_fraction_variance, x))),
                      at_.at(grid_, a_.pressure_mean, x), std::sqrt(std::max(0.0, at_.at(grid_, a_.pressure_variance, x))),
                      at_.at(grid_, a_.gas_velocity_mean, x), u_sd, solids, v, v_rms, at_.at(grid_, a_.solids_flux_mean, x));
  }

 private:
  const grid::StructuredGrid& grid_;
  const probes::AveragedFields& a_;
  const interpolation::Trilinear at_{};
  std::vector<Vec3> solids_v_, solids_v2_;
};

// The interval columns of a probe point: the particle speed |mean particle velocity| and the
// half-widths of the 95 % intervals (probe_point_intervals.hpp); nan where undefined (fmt's spelling).
const char* kIntervalColumns =
    "particle_speed,void_fraction_ci,pressure_ci,gas_u_ci,gas_v_ci,gas_w_ci,particle_u_ci,particle_v_ci,particle_w_ci,"
    "particle_speed_ci";

std::string interval_row(const PointInterval& i) {
  return fmt::format("{},{},{},{},{},{},{},{},{},{}", g(i.particle_speed_mean), g(i.void_fraction), g(i.pressure),
                     g(i.gas_velocity[0]), g(i.gas_velocity[1]), g(i.gas_velocity[2]), g(i.particle_velocity[0]),
                     g(i.particle_velocity[1]), g(i.particle_velocity[2]), g(i.particle_speed));
}

// One row per point, after its position (a line's s, a plane's s and t, then x, y, z); `first` is the
// index of the file's first point among the intervals' points.
void write_points_csv(const fs::path& file, const std::vector<ProbePoint>& points, bool plane, const PointSampler& sample,
                      const ProbePointIntervals& intervals, std::size_t first) {
  std::string text = std::string(plane ? "s,t,x,y,z," : "s,x,y,z,") + kColumns + "," + kIntervalColumns + "\n";
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    const std::string where = plane ? fmt::format("{},{},{}", g(p.s), g(p.t), g3(p.x)) : fmt::format("{},{}", g(p.s), g3(p.x));
    text += fmt::format("{},{},{}\n", where, sample.row(p.x), interval_row(intervals.at(first + k)));
  }
  core::write_file_atomically(file, text);
}

}  // namespace

json write_field_averages(const fs::path& out, const scene::Scene& scene, const grid::StructuredGrid& grid,
                          const probes::FieldAverage& average, const ProbePointIntervals* intervals) {
  const auto a = average.result();
  json files = json::array();
  if (scene.output.field_averages) {
    const auto eps_sd = root(a.void_fraction_variance), p_sd = root(a.pressure_variance);
    const auto u_sd = root(a.gas_velocity_variance), v_rms = root(a.particle_velocity_variance);
    io::write_grid_vtk(out / "field_average.vtk", grid,
                       {{"void_fraction_mean", &a.void_fraction_mean}, {"void_fraction_sd", &eps_sd},
                        {"pressure_mean", &a.pressure_mean}, {"pressure_sd", &p_sd},
                        {"solids_volume_fraction", &a.solids_volume_fraction}},
                       {{"gas_velocity_mean", &a.gas_velocity_mean}, {"gas_velocity_sd", &u_sd},
                        {"particle_velocity_mean", &a.particle_velocity_mean}, {"particle_velocity_rms", &v_rms},
                        {"solids_flux_mean", &a.solids_flux_mean}});
    write_cells_csv(out / "field_average.csv", grid, a);
    files.push_back("field_average.vtk");
    files.push_back("field_average.csv");
  }
  const PointSampler sample(grid, a);
  std::size_t first = 0;
  for (const auto& line : scene.probes.lines) {
    const std::string name = "line_" + line.name + ".csv";
    const auto points = line_points(line);
    write_points_csv(out / name, points, false, sample, *intervals, first);
    first += points.size();
    files.push_back(name);
  }
  for (const auto& plane : scene.probes.planes) {
    const std::string name = "plane_" + plane.name + ".csv";
    const auto points = plane_points(plane);
    write_points_csv(out / name, points, true, sample, *intervals, first);
    first += points.size();
    files.push_back(name);
  }
  json result = {{"samples", a.samples}, {"files", files}};
  if (scene.probes.samples_averages())
    result["intervals"] = {{"level", ProbePointIntervals::kLevel},
                           {"method", "batch means"},
                           {"batches", intervals->batches()},
                           {"batch_samples", intervals->batch_samples()}};
  return result;
}

}  // namespace cfddem::simulation
