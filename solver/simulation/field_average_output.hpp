#pragma once
// The field averages of a run over its statistics window, written as it ends: field_average.vtk
// (cell data for ParaView) and field_average.csv (one row per cell), one line_<name>.csv per
// probe line (scene probes.lines) with the averages sampled along it, and one plane_<name>.csv per
// probe plane (probes.planes).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "solver/grid/structured_grid.hpp"
#include "solver/probes/field_average.hpp"
#include "solver/simulation/probe_point_intervals.hpp"
#include "solver/scene/scene.hpp"

namespace cfddem::simulation {

// Lines and planes also carry the particle speed and the half-widths of their points' 95 %
// intervals (`intervals`, required when the scene has lines or planes). Returns what summary.json
// says of them: {"samples": n, "files": [...], "intervals": {level, method, batches, batch_samples}}.
nlohmann::json write_field_averages(const std::filesystem::path& out, const scene::Scene& scene,
                                    const grid::StructuredGrid& grid, const probes::FieldAverage& average,
                                    const ProbePointIntervals* intervals);

}  // namespace cfddem::simulation
