#pragma once
// Where a probe line's and a probe plane's points lie, in the order their CSV files list them:
// a line's N points evenly from `from` to `to`; a plane's u fastest.
#include <vector>

#include "solver/scene/scene.hpp"

namespace cfddem::simulation {

struct ProbePoint {
  core::Vec3 x;
  core::Real s = 0, t = 0;  // distance along the line, or along the plane's two edges, m
};

std::vector<ProbePoint> line_points(const scene::Probes::Line& line);
std::vector<ProbePoint> plane_points(const scene::Probes::Plane& plane);

}  // namespace cfddem::simulation
