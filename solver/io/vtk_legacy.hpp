#pragma once
// Snapshots for ParaView in the legacy VTK format (VTK file formats 4.2, ASCII): particles
// as POLYDATA vertices with point data, gas fields as STRUCTURED_POINTS cell data. Written
// whole or not at all.
#include <filesystem>
#include <string>
#include <vector>

#include "solver/core/types.hpp"
#include "solver/grid/structured_grid.hpp"

namespace cfddem::io {

struct NamedScalars {
  std::string name;
  const std::vector<core::Real>* values;
};

struct NamedVectors {
  std::string name;
  const std::vector<core::Vec3>* values;
};

// Particles at `positions`; every scalar and vector array has one entry per particle.
void write_particles_vtk(const std::filesystem::path& path, const std::vector<core::Vec3>& positions,
                         const std::vector<NamedScalars>& scalars, const std::vector<NamedVectors>& vectors);

// Cell-centred fields of `grid` (x-fastest order, one value per cell).
void write_grid_vtk(const std::filesystem::path& path, const grid::StructuredGrid& grid,
                    const std::vector<NamedScalars>& scalars, const std::vector<NamedVectors>& vectors);

}  // namespace cfddem::io
