#include "studies/campaign/grid_target.hpp"

#include <cmath>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"
#include "solver/core/size_measure.hpp"
#include "solver/core/units.hpp"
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

// The base scene's value at `pointer` as T; a value of another shape is named, not a JSON type error.
template <class T>
T read(const json& scene, const char* pointer, const std::string& field, const char* shape) {
  const json& v = at(scene, pointer, field);
  try {
    return v.get<T>();
  } catch (const json::exception&) {
    throw InputError(fmt::format("campaign.base_scene {}", pointer), v.is_string() ? v.get<std::string>() : v.dump(),
                     fmt::format("must be {} for a grid target ({})", shape, field));
  }
}

}  // namespace

GridChoice grid_for_target(const json& scene, AxisKind kind, double target, const std::string& field) {
  const auto size = read<std::array<double, 3>>(scene, scene_paths::kDomainSize, field, "three lengths");
  const double d_p = read<double>(scene, scene_paths::kParticleDiameter, field, "a length");
  const auto base_cells = read<std::array<int, 3>>(scene, scene_paths::kGridCells, field, "three cell counts");
  for (int a = 0; a < 3; ++a) {
    if (!(size[a] > 0 && std::isfinite(size[a])) || !(d_p > 0 && std::isfinite(d_p)) || base_cells[a] < 1) {
      throw InputError(field, fmt::format("{:g}", target),
                       fmt::format("needs a base scene with positive sizes (domain {} x {} x {} m, d_p {} m, cells {})",
                                   size[0], size[1], size[2], d_p, base_cells[a]));
    }
  }
  // One measure for the whole sweep, the base mesh's (core::sweep_size_dims keeps a sweep that holds
  // a grid deeper than one cell volume-based, as the seed measured its own).
  const auto dims = core::mesh_size_dims(base_cells);
  const bool pseudo_2d = dims == core::SizeDims::two_d;
  const double s_d = refmap::effective_size({size[0], size[1], size[2]}, dims);
  const double wanted = kind == AxisKind::cell_to_particle ? target * d_p : s_d / target;
  const auto too_many = [&](double cells) {
    return InputError(field, fmt::format("{:g}", target),
                      fmt::format("cannot be met: it needs about {:.3g} cells (a scene holds at most {} per axis and "
                                  "{:.0e} in all)", cells, core::kMaxCellsPerAxis, core::kMaxCellsInAll));
  };
  for (int a = 0; a < 3; ++a) {
    if (!(size[a] / wanted <= core::kMaxCellsPerAxis)) throw too_many(size[a] / wanted);
  }
  // Within kNearEnough of the target the most nearly cubic cell wins, else the nearest.
  constexpr double kNearEnough = 0.02;
  GridChoice best{{1, 1, 1}, 0, 0};
  double best_miss = INFINITY, best_aspect = INFINITY;
  const auto consider = [&](const std::array<int, 3>& n) {
    const core::Length3 cell{size[0] / n[0], size[1] / n[1], size[2] / n[2]};
    const double s_c = refmap::effective_size(cell, dims);
    const double miss = std::abs(std::log(s_c / wanted));
    const double aspect = refmap::aspect_ratio(cell, dims);
    const bool near = miss < kNearEnough, best_near = best_miss < kNearEnough;
    if ((near && (!best_near || aspect < best_aspect)) || (!near && !best_near && miss < best_miss)) {
      best_miss = miss;
      best_aspect = aspect;
      best = {n, s_c / d_p, s_d / s_c};
    }
  };
  // A thin depth holds few cells (1 or 2 across 8 mm): for each depth count the in-plane
  // size that restores the wanted volume-based S_c, so one cell in depth is not a 40 % miss.
  const double depth_exact = size[1] / wanted;
  for (const double n_depth : {std::floor(depth_exact), std::ceil(depth_exact)}) {
    const int n_y = pseudo_2d ? 1 : std::max(1, static_cast<int>(n_depth));
    const double in_plane = pseudo_2d ? wanted : std::sqrt(wanted * wanted * wanted / (size[1] / n_y));
    for (int combo = 0; combo < 4; ++combo) {
      std::array<int, 3> n{0, n_y, 0};
      for (const int i : {0, 2}) {
        const double exact = size[i] / in_plane;
        n[i] = std::max(1, static_cast<int>((combo >> (i / 2)) & 1 ? std::ceil(exact) : std::floor(exact)));
      }
      consider(n);
    }
  }
  const double cells = static_cast<double>(best.cells[0]) * best.cells[1] * best.cells[2];
  if (cells > core::kMaxCellsInAll) throw too_many(cells);
  const double realised = kind == AxisKind::cell_to_particle ? best.cell_to_particle : best.domain_to_cell;
  if (std::abs(realised / target - 1.0) > kGridTargetTolerance) {
    throw InputError(field, fmt::format("{:g}", target),
                     fmt::format("cannot be met: the nearest grid {}x{}x{} gives {:.3g}", best.cells[0], best.cells[1],
                                 best.cells[2], realised));
  }
  return best;
}

}  // namespace cfddem::campaign
