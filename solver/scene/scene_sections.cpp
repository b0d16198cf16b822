#include "solver/scene/scene_sections.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "solver/core/units.hpp"
#include "solver/gas/residual_norm.hpp"

namespace cfddem::scene::sections {

using core::InputError;

namespace {
Vec3 vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }
}  // namespace

void read_domain(core::JsonObject& o, Scene& s) {
  const auto size = o.numbers("size", 3);
  for (int a = 0; a < 3; ++a) {
    if (!(size[a] > 0)) throw InputError(o.path_of("size"), fmt::format("{}", size[a]), "must hold positive lengths (m)");
  }
  s.domain = vec3(size);
}

void read_grid(core::JsonObject& o, Scene& s) {
  const auto cells = o.numbers("cells", 3);
  for (int a = 0; a < 3; ++a) {
    // The range first: a count beyond an int must not reach the cast.
    if (!(cells[a] >= 1 && cells[a] <= core::kMaxCellsPerAxis) || cells[a] != std::floor(cells[a])) {
      throw InputError(o.path_of("cells"), fmt::format("{}", cells[a]), fmt::format("must hold whole cell counts from 1 to {}", core::kMaxCellsPerAxis));
    }
    s.cells[a] = static_cast<int>(cells[a]);
  }
}

namespace {

// gas.inlet_window: {"x": [lo, hi], "y": [lo, hi]}, m from the domain's corner, inside the floor;
// "y" absent: the whole depth (a slot across a pseudo-2-D bed).
gas::InletWindow read_inlet_window(core::JsonObject& o, const Vec3& domain) {
  gas::InletWindow w{{0, 0}, {domain[0], domain[1]}};
  for (int a = 0; a < 2; ++a) {
    const char* key = a == 0 ? "x" : "y";
    if (a == 1 && !o.has(key)) continue;
    const auto range = o.numbers(key, 2);
    if (!(range[0] >= 0 && range[0] < range[1] && range[1] <= domain[a]))
      throw InputError(o.path_of(key), fmt::format("[{}, {}]", range[0], range[1]),
                       fmt::format("must be [lo, hi] with 0 <= lo < hi <= {} m (the domain's {} extent)", domain[a], key));
    w.lo[a] = range[0];
    w.hi[a] = range[1];
  }
  return w;
}

}  // namespace

gas::BoundarySet fluidised_bed_boundaries(const Scene& s, double outlet_pressure) {
  auto b = gas::BoundarySet::fluidised_bed(s.inlet_velocity, s.slip_front_back, outlet_pressure);
  if (s.slip_side_walls) b.sides[gas::kLeft].kind = b.sides[gas::kRight].kind = gas::SideKind::slip_wall;
  b.bottom().window = s.inlet_window;
  return b;
}

void read_gas(core::JsonObject& o, Scene& s) {
  // Physical bounds, so that a slip of the exponent is refused rather than run into a divergence:
  // from a rarefied gas to mercury (13,500 kg/m3), and from below hydrogen's viscosity
  // (8.9e-6 Pa s at 300 K, the least of any gas) to above glycerol's (1.4 Pa s at 20 C).
  s.gas.density = o.positive("density", s.gas.density);
  if (!(s.gas.density >= 1e-3 && s.gas.density <= 2e4))
    throw InputError(o.path_of("density"), fmt::format("{}", s.gas.density),
                     "must lie in [0.001, 20000] kg/m3 (a rarefied gas to mercury)");
  s.gas.viscosity = o.positive("viscosity", s.gas.viscosity);
  if (!(s.gas.viscosity >= 1e-6 && s.gas.viscosity <= 100))
    throw InputError(o.path_of("viscosity"), fmt::format("{}", s.gas.viscosity),
                     "must lie in [1e-6, 100] Pa s (below any gas: hydrogen is 8.9e-6 Pa s at 300 K; above "
                     "glycerol, 1.4 Pa s)");
  s.inlet_velocity = o.positive("inlet_velocity", s.inlet_velocity);
  s.inlet_ramp = o.in_range("inlet_ramp", 0.0, 1e6, s.inlet_ramp);
  s.slip_front_back = o.choice("front_back_walls", {"no_slip", "slip"}, s.slip_front_back ? "slip" : "no_slip") == "slip";
  s.slip_side_walls = o.choice("side_walls", {"no_slip", "slip"}, s.slip_side_walls ? "slip" : "no_slip") == "slip";
  if (auto w = o.optional_object("inlet_window")) {
    s.inlet_window = read_inlet_window(*w, s.domain);
    w->finish();
  }
  const double outlet = o.number("outlet_pressure", 0.0);
  s.convection = gas::convection_scheme_named(o.choice("convection", gas::convection_scheme_names(), "quick").c_str());
  if (auto simple = o.optional_object("simple")) {
    auto& p = s.simple;
    p.residual_tolerance = simple->in_range("residual_tolerance", 1e-12, 1.0, p.residual_tolerance);
    p.max_iterations = static_cast<int>(simple->integer("max_iterations", 1, 100000, p.max_iterations));
    const std::string algorithm = simple->choice("algorithm", core::choice_names(gas::kPressureVelocityCouplings),
                                                 core::name_of_choice(gas::kPressureVelocityCouplings, p.algorithm));
    p.algorithm = core::choice_named(gas::kPressureVelocityCouplings, algorithm, simple->path_of("algorithm"));
    p.velocity_relaxation = simple->in_range("velocity_relaxation", 0.01, 1.0, p.velocity_relaxation);
    p.pressure_relaxation =
        simple->in_range("pressure_relaxation", 0.01, 1.0, gas::default_pressure_relaxation(p.algorithm));
    const std::string solver = simple->choice("pressure_solver", core::choice_names(gas::kPressureSolvers),
                                              pressure_solver_name(p.pressure_solver).data());
    p.pressure_solver = core::choice_named(gas::kPressureSolvers, solver, simple->path_of("pressure_solver"));
    p.courant_limit = simple->positive("courant_limit", p.courant_limit);
    p.intermediate_pressure_tolerance =
        simple->in_range("intermediate_pressure_tolerance", p.pressure_solver_tolerance, 0.5, p.intermediate_pressure_tolerance);
    (void)simple->choice("residual_norm", {gas::kResidualNorm}, gas::kResidualNorm);  // stated, not chosen
    simple->finish();
  }
  s.boundaries = fluidised_bed_boundaries(s, outlet);
}

void read_particles(core::JsonObject& o, const std::filesystem::path& folder, Scene& s) {
  s.particle_diameter = o.positive("diameter", s.particle_diameter);
  s.particle_density = o.positive("density", s.particle_density);
  auto initial = o.object("initial");
  if (initial.has("bed_file") == initial.has("pour")) {
    throw InputError(initial.path(), "", "needs exactly one of bed_file (a settled bed) or pour");
  }
  if (initial.has("bed_file")) {
    const std::filesystem::path file = initial.text("bed_file");
    s.initial.bed_file = file.is_absolute() ? file : folder / file;
  } else {
    auto pour = initial.object("pour");
    dem::PourSpec p;
    p.count = static_cast<int>(pour.integer("count", 1, 10'000'000));
    p.seed = static_cast<std::uint64_t>(pour.integer("seed", 0, 1L << 40, 1));
    p.fill_height = pour.positive("fill_height", p.fill_height);
    p.spacing = pour.positive("spacing", p.spacing);
    pour.finish();
    s.initial.pour = p;
  }
  initial.finish();
}

void read_contact(core::JsonObject& o, Scene& s) {
  auto& d = s.dem;
  d.normal_stiffness = o.positive("normal_stiffness", d.normal_stiffness);
  d.restitution = o.in_range("restitution", 0.01, 1.0, d.restitution);
  d.wall_restitution = o.in_range("wall_restitution", 0.01, 1.0, d.wall_restitution);
  d.friction = o.in_range("friction", 0.0, 10.0, d.friction);
  const double wall_friction = o.in_range("wall_friction", 0.0, 10.0, d.walls.friction[0]);
  d.walls.friction.fill(wall_friction);
  const auto tangential = o.choice("tangential", core::choice_names(dem::kTangentialModels),
                                   core::name_of_choice(dem::kTangentialModels, d.tangential));
  d.tangential = core::choice_named(dem::kTangentialModels, tangential, o.path_of("tangential"));
  d.tangential_stiffness_ratio = o.in_range("tangential_stiffness_ratio", 0.0, 1.0, d.tangential_stiffness_ratio);
  d.rolling_friction = o.in_range("rolling_friction", 0.0, 1.0, d.rolling_friction);
}

// The DEM's neighbour lists: a numerical choice, not physics (the same contacts for any skin that
// the particles do not outrun; solver/dem/dem_settings.hpp).
void read_neighbour_list(core::JsonObject& o, Scene& s) {
  auto& d = s.dem;
  d.skin = o.in_range("skin", 1e-7, 0.1, d.skin);
  d.near_skin = o.in_range("near_skin", 1e-8, d.skin, std::min(d.near_skin, d.skin));
  d.sort_every_builds = static_cast<int>(o.integer("sort_every_builds", 0, 1000000, d.sort_every_builds));
}

void read_coupling(core::JsonObject& o, Scene& s) {
  auto& c = s.coupling;
  c.fluid_time_step = o.positive("fluid_time_step", c.fluid_time_step);
  c.dem_substeps = static_cast<int>(o.integer("dem_substeps", 1, 100000, c.dem_substeps));
  c.drag_law = drag::drag_law_from_name(o.choice("drag_law", drag::drag_law_names(), drag::name_of(c.drag_law).data()),
                                        o.path_of("drag_law"));
  const auto coupling_name = o.choice("drag_coupling", core::choice_names(coupling::kDragCouplings),
                                      core::name_of_choice(coupling::kDragCouplings, c.drag_coupling));
  c.drag_coupling = core::choice_named(coupling::kDragCouplings, coupling_name, o.path_of("drag_coupling"));
  c.interpolation = core::alternative_named<interpolation::Scheme>(
      o.choice("interpolation", core::alternative_names<interpolation::Scheme>(),
               core::name_of_alternative(c.interpolation).data()),
      o.path_of("interpolation"));
  c.pressure_gradient_force = o.boolean("pressure_gradient_force", c.pressure_gradient_force);
  s.dem.time_step = c.fluid_time_step / c.dem_substeps;
}

void read_void_fraction(core::JsonObject& o, Scene& s) {
  s.coupling.void_fraction =
      void_fraction::method_from_name(o.choice("method", void_fraction::method_names(), "exact"),
                                      o.path_of("method"));
  if (const auto* clamp = o.optional("clamp"); clamp && !clamp->is_null()) {
    s.coupling.clamp = void_fraction::EpsClamp::at(o.in_range("clamp", 0.0, 0.999));
  }
}

// probes.lines: [{"name": "z45", "from": [x, y, z], "to": [x, y, z], "points": 40}], inside the domain.
void read_lines(core::JsonObject& o, Scene& s) {
  if (!o.has("lines")) return;
  const auto& lines = o.required("lines");
  if (!lines.is_array()) throw InputError(o.path_of("lines"), lines.dump(), "must be an array of {name, from, to, points}");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    core::JsonObject l(lines[i], fmt::format("{}[{}]", o.path_of("lines"), i));
    Probes::Line line;
    line.name = l.label("name");
    for (auto* end : {&line.from, &line.to}) {
      const char* key = end == &line.from ? "from" : "to";
      const auto x = l.numbers(key, 3);
      *end = Vec3(x[0], x[1], x[2]);
      if ((end->array() < 0).any() || (end->array() > s.domain.array()).any())
        throw InputError(l.path_of(key), l.required(key).dump(), "must be a point [x, y, z] inside the domain");
    }
    line.points = static_cast<int>(l.integer("points", 2, 100000));
    line.series = l.boolean("series", false);
    for (const auto& other : s.probes.lines)
      if (other.name == line.name) throw InputError(l.path_of("name"), line.name, "repeats a line's name");
    l.finish();
    s.probes.lines.push_back(line);
  }
}

// probes.planes: [{"name": "front", "origin": [x, y, z], "u_end": [x, y, z], "v_end": [x, y, z],
// "points": [n_u, n_v]}]: all four corners inside the domain, the two edges neither zero nor parallel.
void read_planes(core::JsonObject& o, Scene& s) {
  if (!o.has("planes")) return;
  const auto& planes = o.required("planes");
  if (!planes.is_array())
    throw InputError(o.path_of("planes"), planes.dump(), "must be an array of {name, origin, u_end, v_end, points}");
  const auto inside = [&](const Vec3& x) { return (x.array() >= 0).all() && (x.array() <= s.domain.array()).all(); };
  for (std::size_t i = 0; i < planes.size(); ++i) {
    core::JsonObject p(planes[i], fmt::format("{}[{}]", o.path_of("planes"), i));
    Probes::Plane plane;
    plane.name = p.label("name");
    for (const char* key : {"origin", "u_end", "v_end"}) {
      const auto x = p.numbers(key, 3);
      Vec3& corner = key[0] == 'o' ? plane.origin : key[0] == 'u' ? plane.u_end : plane.v_end;
      corner = Vec3(x[0], x[1], x[2]);
      if (!inside(corner)) throw InputError(p.path_of(key), p.required(key).dump(), "must be a point [x, y, z] inside the domain");
    }
    const Vec3 u = plane.u_end - plane.origin, v = plane.v_end - plane.origin;
    if (!(u.cross(v).norm() > 1e-12 * u.norm() * v.norm()) || u.norm() == 0 || v.norm() == 0)
      throw InputError(p.path(), plane.name, "needs two edges, u_end - origin and v_end - origin, neither zero nor parallel");
    if (!inside(plane.u_end + v))
      throw InputError(p.path(), plane.name, "has its fourth corner, u_end + v_end - origin, outside the domain");
    const auto& n = p.required("points");
    // Each count is read as a double first, so no huge integer is narrowed or multiplied.
    const auto count = [&](std::size_t k) {
      return n.is_array() && n.size() == 2 && n[k].is_number_integer() ? n[k].get<double>() : 0.0;
    };
    if (!(count(0) >= 2 && count(1) >= 2 && count(0) * count(1) <= 1e6))
      throw InputError(p.path_of("points"), n.dump(), "must be [n_u, n_v], whole numbers of at least 2, at most 1e6 points in all");
    plane.points = {static_cast<int>(count(0)), static_cast<int>(count(1))};
    for (const auto& other : s.probes.planes)
      if (other.name == plane.name) throw InputError(p.path_of("name"), plane.name, "repeats a plane's name");
    p.finish();
    s.probes.planes.push_back(plane);
  }
}

void read_probes(core::JsonObject& o, Scene& s) {
  if (o.has("pressure_heights")) {
    const auto& h = o.required("pressure_heights");
    if (!h.is_array()) throw InputError(o.path_of("pressure_heights"), h.dump(), "must be an array of heights (m)");
    s.probes.pressure_heights.clear();
    for (const auto& z : h) {
      if (!z.is_number() || z.get<double>() < 0 || z.get<double>() > s.domain[2]) {
        throw InputError(o.path_of("pressure_heights"), z.dump(), fmt::format("must lie in [0, {}] m", s.domain[2]));
      }
      s.probes.pressure_heights.push_back(z.get<double>());
    }
  }
  if (o.has("voidage_points")) {
    const auto& pts = o.required("voidage_points");
    if (!pts.is_array()) throw InputError(o.path_of("voidage_points"), pts.dump(), "must be an array of [x, y, z]");
    s.probes.voidage_points.clear();
    for (const auto& p : pts) {
      const bool ok = p.is_array() && p.size() == 3 && p[0].is_number() && p[1].is_number() && p[2].is_number();
      const Vec3 x = ok ? Vec3(p[0].get<double>(), p[1].get<double>(), p[2].get<double>()) : Vec3::Zero();
      if (!ok || (x.array() < 0).any() || (x.array() > s.domain.array()).any()) {
        throw InputError(o.path_of("voidage_points"), p.dump(), "must hold points [x, y, z] inside the domain");
      }
      s.probes.voidage_points.push_back(x);
    }
  }
  s.probes.bed_height_quantile = o.in_range("bed_height_quantile", 0.5, 1.0, s.probes.bed_height_quantile);
  read_lines(o, s);
  read_planes(o, s);
  // null or absent: off. A bed file's particle count is known only when it is read (TrackedParticleProbe).
  if (const auto* t = o.optional("tracked_particle"); t && !t->is_null()) {
    const long count = s.initial.pour ? s.initial.pour->count : std::numeric_limits<int>::max();
    s.probes.tracked_particle = static_cast<int>(o.integer("tracked_particle", 0, count - 1));
  }
}

void read_output(core::JsonObject& o, Scene& s) {
  s.output.series_every = static_cast<int>(o.integer("series_every", 1, 1000000, s.output.series_every));
  s.output.vtk_every = o.in_range("vtk_every", 0.0, 1e6, s.output.vtk_every);
  s.output.checkpoint_every = o.in_range("checkpoint_every", 0.0, 1e6, s.output.checkpoint_every);
  s.output.field_averages = o.boolean("field_averages", s.output.field_averages);
}

}  // namespace cfddem::scene::sections
