#include "solver/io/vtk_legacy.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"

namespace cfddem::io {

namespace {

void check_size(std::size_t got, std::size_t want, const std::string& name) {
  if (got != want) throw std::invalid_argument(fmt::format("VTK array '{}' has {} values, needs {}", name, got, want));
}

void append_arrays(std::string& out, std::size_t count, const std::vector<NamedScalars>& scalars,
                   const std::vector<NamedVectors>& vectors) {
  for (const auto& s : scalars) {
    check_size(s.values->size(), count, s.name);
    out += fmt::format("SCALARS {} double 1\nLOOKUP_TABLE default\n", s.name);
    for (const auto v : *s.values) out += fmt::format("{:.9g}\n", v);
  }
  for (const auto& v : vectors) {
    check_size(v.values->size(), count, v.name);
    out += fmt::format("VECTORS {} double\n", v.name);
    for (const auto& x : *v.values) out += fmt::format("{:.9g} {:.9g} {:.9g}\n", x[0], x[1], x[2]);
  }
}

}  // namespace

void write_particles_vtk(const std::filesystem::path& path, const std::vector<core::Vec3>& positions,
                         const std::vector<NamedScalars>& scalars, const std::vector<NamedVectors>& vectors) {
  const std::size_t n = positions.size();
  std::string out = "# vtk DataFile Version 4.2\ncfddem particles\nASCII\nDATASET POLYDATA\n";
  out += fmt::format("POINTS {} double\n", n);
  for (const auto& p : positions) out += fmt::format("{:.9g} {:.9g} {:.9g}\n", p[0], p[1], p[2]);
  out += fmt::format("VERTICES {} {}\n", n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) out += fmt::format("1 {}\n", i);
  out += fmt::format("POINT_DATA {}\n", n);
  append_arrays(out, n, scalars, vectors);
  core::write_file_atomically(path, out);
}

void write_grid_vtk(const std::filesystem::path& path, const grid::StructuredGrid& g,
                    const std::vector<NamedScalars>& scalars, const std::vector<NamedVectors>& vectors) {
  const auto& n = g.cells();
  const auto& lo = g.box().lo;
  std::string out = "# vtk DataFile Version 4.2\ncfddem gas fields\nASCII\nDATASET STRUCTURED_POINTS\n";
  out += fmt::format("DIMENSIONS {} {} {}\n", n[0] + 1, n[1] + 1, n[2] + 1);  // points = cells + 1
  out += fmt::format("ORIGIN {:.9g} {:.9g} {:.9g}\n", lo[0], lo[1], lo[2]);
  out += fmt::format("SPACING {:.9g} {:.9g} {:.9g}\n", g.spacing(0), g.spacing(1), g.spacing(2));
  out += fmt::format("CELL_DATA {}\n", g.cell_count());
  append_arrays(out, g.cell_count(), scalars, vectors);
  core::write_file_atomically(path, out);
}

}  // namespace cfddem::io
