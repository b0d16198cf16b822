#pragma once
// A scene: everything one `cfddem run` needs, typed and validated, SI units. Defaults come
// from each module's settings (DemSettings, SimpleSettings, GasProperties, CouplingSettings),
// so there is one source of defaults per module. JSON keys and defaults: README "Scenes".
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/coupling/coupling_settings.hpp"
#include "solver/dem/dem_settings.hpp"
#include "solver/dem/poured_bed.hpp"
#include "solver/gas/boundary_set.hpp"
#include "solver/gas/convection_scheme.hpp"
#include "solver/gas/gas_properties.hpp"
#include "solver/gas/simple_settings.hpp"

namespace cfddem::scene {

using core::Real;
using core::Vec3;

struct InitialBed {
  std::filesystem::path bed_file;      // a settled bed (dem::read_bed_csv), or
  std::optional<dem::PourSpec> pour;   // a loose lattice poured at the start
};

struct Probes {
  std::vector<Real> pressure_heights{0.005, 0.045};     // cross-section averaged pressure, m above the floor
  std::vector<Vec3> voidage_points;                      // default: mid-width, mid-depth at 45 mm
  Real bed_height_quantile = 0.95;
  // The term audit of the seed's Appendices A and B (series.csv tracked_* columns): an index into the
  // particle list at t = 0 (the bed file's rows or the poured order); absent: off, nothing computed.
  std::optional<int> tracked_particle;
  // Time-averaged profiles along straight lines, sampled from the averaged fields at the end
  // (solver/simulation/field_average_output.hpp), with the intervals of probe_point_intervals.hpp;
  // any line turns the field averages on.
  struct Line {
    std::string name;
    Vec3 from, to;
    int points = 2;
    bool series = false;  // also line_<name>_series.csv: the void fraction and pressure at its points, every row
  };
  std::vector<Line> lines;
  // Time-averaged fields on a plane (OpenFOAM's sample "plane" on a structured set of points): the
  // parallelogram origin + s (u_end - origin) + t (v_end - origin), s and t in [0, 1], at
  // points[0] x points[1] points, sampled like a line.
  struct Plane {
    std::string name;
    Vec3 origin, u_end, v_end;
    std::array<int, 2> points{2, 2};
  };
  std::vector<Plane> planes;
  // Lines and planes are sampled from the field averages, which they turn on.
  bool samples_averages() const { return !lines.empty() || !planes.empty(); }
};

struct Output {
  int series_every = 10;      // fluid steps between rows of series.csv
  Real vtk_every = 0.0;       // s between VTK snapshots; 0: none
  Real checkpoint_every = 0;  // s between checkpoints; 0: none
  // field_average.vtk and .csv over the statistics window (solver/probes/field_average.hpp)
  bool field_averages = false;
};

struct Scene {
  std::string name;
  Vec3 domain;                       // l_x, l_y (depth), l_z (vertical); origin at a corner
  core::Index3 cells;
  Vec3 gravity{0, 0, -9.81};
  gas::GasProperties gas;
  Real inlet_velocity = 0.9;         // superficial, m/s
  Real inlet_ramp = 0.0;             // s to ramp the inlet from 0 (0: none)
  bool slip_front_back = false;
  bool slip_side_walls = false;      // the x walls (left, right)
  // The slot or orifice the inlet feeds through, in the floor's x, y (m); absent: the whole floor.
  std::optional<gas::InletWindow> inlet_window;
  gas::BoundarySet boundaries;
  gas::SimpleSettings simple;
  gas::ConvectionScheme convection = gas::Quick{};
  Real particle_diameter = 1.545e-3;
  Real particle_density = 1150.0;
  InitialBed initial;
  dem::DemSettings dem;              // time step and walls follow from coupling and domain
  coupling::CouplingSettings coupling;
  Real duration = 10.0;
  std::array<Real, 2> statistics_window{5.0, 10.0};
  Probes probes;
  Output output;
};

// Throws core::InputError naming the full key path ("scene.coupling.drag_law") for an
// unknown key, a wrong type or a value outside its rule. Relative file paths are taken
// from `folder` (the scene file's).
Scene parse_scene(const nlohmann::json& json, const std::filesystem::path& folder);
Scene read_scene_file(const std::filesystem::path& path);

// Every value the run uses, defaults included: written next to the results.
nlohmann::json resolved_scene(const Scene& scene);

}  // namespace cfddem::scene
