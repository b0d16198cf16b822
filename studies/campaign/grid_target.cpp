#include "studies/campaign/grid_target.hpp"

#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "studies/campaign/run_plan.hpp"
#include "studies/campaign/scene_paths.hpp"
#include "studies/refmap/size_measures.hpp"

namespace cfddem::campaign {

using core::InputError;
using nlohmann::json;

namespace {

const json& at(const json& scene, const char* pointer, const std::string& field) {
  const json::json_pointer p(pointer);
  if (!scene.contains(p)) throw InputError(field, pointer, "is needed in the base scene for a grid target");
  return scene.at(p);
}

}  // namespace

GridChoice grid_for_target(const json& scene, AxisKind kind, double target, const std::string& field) {
  const auto size = at(scene, scene_paths::kDomainSize, field).get<std::array<double, 3>>();
  const double d_p = at(scene, scene_paths::kParticleDiameter, field).get<double>();
  const auto base_cells = at(scene, scene_paths::kGridCells, field).get<std::array<int, 3>>();
  const bool pseudo_2d = base_cells[1] == 1;
  const auto dims = pseudo_2d ? refmap::Dims::two_d : refmap::Dims::three_d;
  const double s_d = refmap::effective_size({size[0], size[1], size[2]}, dims);
  const double wanted = kind == AxisKind::cell_to_particle ? target * d_p : s_d / target;
  GridChoice best{{1, 1, 1}, 0, 0};
  double best_miss = INFINITY;
  for (int combo = 0; combo < 8; ++combo) {
    std::array<int, 3> n{};
    for (int i = 0; i < 3; ++i) {
      const double exact = size[i] / wanted;
      n[i] = std::max(1, static_cast<int>((combo >> i) & 1 ? std::ceil(exact) : std::floor(exact)));
    }
    if (pseudo_2d) n[1] = 1;
    const double s_c = refmap::effective_size({size[0] / n[0], size[1] / n[1], size[2] / n[2]}, dims);
    const double miss = std::abs(std::log(s_c / wanted));
    if (miss < best_miss) {
      best_miss = miss;
      best = {n, s_c / d_p, s_d / s_c};
    }
  }
  const double realised = kind == AxisKind::cell_to_particle ? best.cell_to_particle : best.domain_to_cell;
  if (std::abs(realised / target - 1.0) > kGridTargetTolerance) {
    throw InputError(field, fmt::format("{:g}", target),
                     fmt::format("cannot be met: the nearest grid {}x{}x{} gives {:.3g}", best.cells[0], best.cells[1],
                                 best.cells[2], realised));
  }
  return best;
}

}  // namespace cfddem::campaign
