#include "solver/simulation/probe_points.hpp"

namespace cfddem::simulation {

using core::Real;

std::vector<ProbePoint> line_points(const scene::Probes::Line& line) {
  std::vector<ProbePoint> out;
  const Real length = (line.to - line.from).norm();
  for (int k = 0; k < line.points; ++k) {
    const Real t = line.points > 1 ? static_cast<Real>(k) / (line.points - 1) : 0.0;
    out.push_back({line.from + t * (line.to - line.from), t * length, 0.0});
  }
  return out;
}

std::vector<ProbePoint> plane_points(const scene::Probes::Plane& plane) {
  std::vector<ProbePoint> out;
  const core::Vec3 u = plane.u_end - plane.origin, v = plane.v_end - plane.origin;
  for (int j = 0; j < plane.points[1]; ++j) {
    const Real b = static_cast<Real>(j) / (plane.points[1] - 1);
    for (int i = 0; i < plane.points[0]; ++i) {
      const Real a = static_cast<Real>(i) / (plane.points[0] - 1);
      out.push_back({plane.origin + a * u + b * v, a * u.norm(), b * v.norm()});
    }
  }
  return out;
}

}  // namespace cfddem::simulation
