#include "solver/gas/momentum_assembly.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/momentum_faces.hpp"
#include "solver/gas/parallel_loop.hpp"

namespace cfddem::gas {

namespace {

bool is_outlet_face(const grid::StructuredGrid& grid, const BoundarySet& bc, int axis, int m) {
  return axis == 2 && m == grid.cells(2) && bc.has_outlet();
}

// What one momentum node needs about its neighbourhood, gathered once per node.
struct Node {
  Index3 q;
  std::size_t n;
  int m;            // index along the velocity's own axis
  Real w_lo, w_hi;  // share of the cells below (m-1) and above (m) in the control volume
  std::size_t cell_lo, cell_hi;
};

template <class Scheme>
class MomentumAssembler {
 public:
  // from_faces: the convective terms of the nodes whose volume spans both cells from face arrays
  // (momentum_faces.hpp), else every node's computed at the node.
  MomentumAssembler(const MomentumProblem& p, int axis, GasFields& f, StencilSystem& s, bool from_faces)
      : from_faces_(from_faces),
        p_(p),
        a_(axis),
        f_(f),
        sys_(s),
        layout_(p.grid.cells(), axis),
        u_(f.velocity[axis]),
        flux_layout_{FaceLayout(p.grid.cells(), 0), FaceLayout(p.grid.cells(), 1), FaceLayout(p.grid.cells(), 2)},
        faces_(scratch_faces()) {
    for (int b = 0; b < 3; ++b) {
      diffusion_[b] = p.gas.viscosity * p.grid.face_area(b) / p.grid.spacing(b);
      if (!from_faces) continue;
      faces_.flux[b].resize(layout_.size);
      if constexpr (Scheme::active) faces_.correction[b].resize(layout_.size);
    }
  }

  ScaledResidual run() {
    const Index3 dims = layout_.dims;
    LayerSums sums(dims[2]);
    const bool parallel = static_cast<long>(layout_.size) >= kParallelMinimumNodes;
    if (from_faces_) {
#pragma omp parallel for schedule(static) if (parallel)
      for (int k = 0; k < dims[2]; ++k) fill_momentum_faces<Scheme>(layout_, flux_layout_, f_, k, faces_);
    }
#pragma omp parallel for schedule(static) if (parallel)
    for (int k = 0; k < dims[2]; ++k) {
      Real absolute = 0, scale = 0;
      for (int j = 0; j < dims[1]; ++j)
        for (int i = 0; i < dims[0]; ++i) {
          const Index3 q{i, j, k};
          const std::size_t n = layout_.linear(q);
          const int m = q[a_];
          if ((m == 0 || m == dims[a_] - 1) && !is_outlet_face(p_.grid, p_.boundaries, a_, m)) {
            fix_node(n);
            continue;
          }
          const Node node = make_node(q, n);
          const bool spans_both_cells = from_faces_ && node.w_lo > 0 && node.w_hi > 0;
          absolute += std::abs(spans_both_cells ? assemble_node<true>(node) : assemble_node<false>(node));
          scale += sys_.diagonal[n] * p_.velocity_relaxation * std::max(average(p_.cell_speed, node), p_.speed_floor);
        }
      sums.set(k, absolute, scale);
    }
    const auto [absolute, scale] = sums.total();
    return {absolute, scale};
  }

 private:
  Node make_node(const Index3& q, std::size_t n) const {
    Node node{q, n, q[a_], 0, 0, 0, 0};
    const Index3& cells = p_.grid.cells();
    node.w_lo = node.m > 0 ? Real(0.5) : Real(0);
    node.w_hi = node.m < cells[a_] ? Real(0.5) : Real(0);
    Index3 c = q;
    c[a_] = node.m - 1;
    if (node.m > 0) node.cell_lo = cell_linear(cells, c);
    c[a_] = node.m;
    if (node.m < cells[a_]) node.cell_hi = cell_linear(cells, c);
    return node;
  }

  void fix_node(std::size_t n) {
    sys_.diagonal[n] = 1;
    for (auto& a : sys_.neighbour) a[n] = 0;
    sys_.rhs[static_cast<Eigen::Index>(n)] = u_[n];
    f_.pressure_coefficient[a_][n] = 0;
  }

  // Control-volume average of a cell field (the volume spans half of each adjacent cell).
  Real average(const std::vector<Real>& field, const Node& node) const {
    const Real lo = node.w_lo > 0 ? node.w_lo * field[node.cell_lo] : 0;
    const Real hi = node.w_hi > 0 ? node.w_hi * field[node.cell_hi] : 0;
    return (lo + hi) / (node.w_lo + node.w_hi);
  }

  // Mass flux through the face of a cell adjacent to the node, normal to b (b != a), on side `high`.
  Real lateral_flux(const Node& node, int b, int high) const {
    const auto face_of = [&](int cell_along_a) {
      Index3 c = node.q;
      c[a_] = cell_along_a;
      c[b] = node.q[b] + high;
      return f_.mass_flux[b][flux_layout_[b].linear(c)];
    };
    Real flux = 0;
    if (node.w_lo > 0) flux += node.w_lo * face_of(node.m - 1);
    if (node.w_hi > 0) flux += node.w_hi * face_of(node.m);
    return flux;
  }

  // a_P / alpha_u for SIMPLE; SIMPLEC subtracts the neighbours' coefficients sum a_nb, which stay
  // below it (the time, drag and outflow terms and 1 / alpha_u > 1 keep it positive), but never lets
  // the denominator fall under (1 / alpha_u - 1) a_P, the part under-relaxation alone adds.
  Real correction_denominator(Real relaxed, Real neighbour_coefficients) const {
    if (!p_.consistent_correction) return relaxed;
    return std::max(relaxed - neighbour_coefficients, relaxed * (1 - p_.velocity_relaxation));
  }

  // kFromFaces: the node's volume spans both adjacent cells (share 1) and faces_ holds its
  // convective terms (momentum_faces.hpp); otherwise (the outlet's half volumes) they are
  // computed here.
  template <bool kFromFaces>
  Real assemble_node(const Node& node) {
    const std::size_t n = node.n;
    const Real mu = p_.gas.viscosity;
    const Real share = node.w_lo + node.w_hi;
    Real diag = 0, rhs = 0, neighbour_sum = 0, neighbour_coefficients = 0;
    for (int b = 0; b < 3; ++b) {
      const Real area = p_.grid.face_area(b) * (b == a_ ? 1 : share);
      for (int high = 0; high < 2; ++high) {
        const int s = 2 * b + high;
        const int dir = high ? 1 : -1;
        sys_.neighbour[s][n] = 0;
        Real flux_out;
        Real diffusion;
        if (b == a_) {
          if (high && node.w_hi == 0) {  // the outlet plane: zero-gradient outflow, no viscous stress
            outflow(f_.mass_flux[a_][n], n, diag, rhs);
            continue;
          }
          flux_out = kFromFaces ? face_flux(b, high, n)
                                : dir * Real(0.5) * (f_.mass_flux[a_][n] + f_.mass_flux[a_][n + dir * layout_.stride[a_]]);
          diffusion = kFromFaces ? diffusion_[b] : mu * area / p_.grid.spacing(b);
        } else if (!layout_.inside(b, node.q[b] + dir)) {
          boundary_side(node, b, high, area, diag, rhs);
          continue;
        } else {
          flux_out = kFromFaces ? face_flux(b, high, n) : dir * lateral_flux(node, b, high);
          diffusion = kFromFaces ? diffusion_[b] : mu * area / p_.grid.spacing(b);
        }
        const std::size_t nb = n + dir * static_cast<long>(layout_.stride[b]);
        const Real a_nb = diffusion + std::max(-flux_out, Real(0));
        sys_.neighbour[s][n] = a_nb;
        neighbour_coefficients += a_nb;
        neighbour_sum += a_nb * u_[nb];
        diag += diffusion + std::max(flux_out, Real(0));
        // Where no flux crosses the face the stored correction is 0 and a node's own would be
        // multiplied by +-0: rhs - (+-0) is rhs, as rhs, summed from +0, is never -0.
        if constexpr (Scheme::active)
          rhs -= flux_out * (kFromFaces ? faces_.correction[b][high ? n : nb] : deferred_correction(node, b, dir, flux_out, nb));
      }
    }
    const Real volume = p_.grid.cell_volume() * share;
    const Real eps = average(f_.void_fraction, node);
    const Real rho = p_.gas.density;
    diag += rho * eps * volume * p_.inverse_time_step;
    rhs += rho * average(f_.void_fraction_old, node) * volume * p_.inverse_time_step * f_.velocity_old[a_][n];
    const Real p_hi = node.w_hi > 0 ? f_.pressure[node.cell_hi] : p_.boundaries.side(2, 1).pressure;
    rhs -= eps * (p_hi - f_.pressure[node.cell_lo]) * p_.grid.face_area(a_);
    rhs += rho * eps * p_.gas.gravity[a_] * volume;
    if (p_.source.active()) {
      diag += average(p_.source.implicit_coefficient, node) * volume;
      rhs += average(p_.source.explicit_force[a_], node) * volume;
    }
    const Real residual = rhs + neighbour_sum - diag * u_[n];
    const Real relaxed = diag / p_.velocity_relaxation;
    sys_.diagonal[n] = relaxed;
    sys_.rhs[static_cast<Eigen::Index>(n)] = rhs + (relaxed - diag) * u_[n];
    f_.pressure_coefficient[a_][n] = eps * p_.grid.face_area(a_) / correction_denominator(relaxed, neighbour_coefficients);
    return residual;
  }

  // The flux out of node n through its side `high` along b, from faces_.
  Real face_flux(int b, int high, std::size_t n) const {
    return high ? faces_.flux[b][n] : -faces_.flux[b][n - layout_.stride[b]];
  }

  // One set of face arrays per thread, kept between assemblies (the three axes of a small grid
  // are assembled side by side, each on one thread).
  static MomentumFaces& scratch_faces() {
    thread_local MomentumFaces faces;
    return faces;
  }

  // Outflow carrying the node's own velocity (zero gradient); backflow is treated explicitly.
  void outflow(Real flux_out, std::size_t n, Real& diag, Real& rhs) const {
    if (flux_out >= 0)
      diag += flux_out;
    else
      rhs -= flux_out * u_[n];
  }

  void boundary_side(const Node& node, int b, int high, Real area, Real& diag, Real& rhs) const {
    const Side& side = p_.boundaries.side(b, high);
    const Real wall_diffusion = 2 * p_.gas.viscosity * area / p_.grid.spacing(b);
    switch (side.kind) {
      case SideKind::no_slip_wall:  // ghost node mirrored through the wall
        diag += wall_diffusion;
        rhs += wall_diffusion * side.wall_velocity[a_];
        break;
      case SideKind::slip_wall:
        break;
      case SideKind::velocity_inlet:  // the inflow carries no tangential momentum, u_t = 0 on the inlet
        diag += wall_diffusion;
        break;
      case SideKind::pressure_outlet:
        outflow(lateral_flux(node, b, high), node.n, diag, rhs);
        break;
    }
  }

  // phi_scheme - phi_upwind on the node's side `dir` along b, from the current iterate: the
  // correction of the face between the lower node and the upper one (momentum_faces.hpp), whose
  // flux along +b is the flux out of the node on its high side and minus it on its low side.
  Real deferred_correction(const Node& node, int b, int dir, Real flux_out, std::size_t nb) const {
    const long stride = static_cast<long>(layout_.stride[b]);
    const int lower = dir > 0 ? node.q[b] : node.q[b] - 1;  // the face's lower node along b
    return face_correction<Scheme>(u_.data(), static_cast<long>(dir > 0 ? node.n : nb), stride, dir * flux_out,
                                   layout_.inside(b, lower - 1), layout_.inside(b, lower + 2));
  }

  bool from_faces_;
  const MomentumProblem& p_;
  int a_;
  GasFields& f_;
  StencilSystem& sys_;
  FaceLayout layout_;
  const std::vector<Real>& u_;
  std::array<FaceLayout, 3> flux_layout_;
  MomentumFaces& faces_;
  std::array<Real, 3> diffusion_;  // mu A_b / h_b of a volume spanning both cells
};

ScaledResidual assemble(const MomentumProblem& problem, const ConvectionScheme& scheme, int axis, GasFields& fields,
                        StencilSystem& system, bool from_faces) {
  return std::visit(
      [&](auto chosen) {
        using Scheme = decltype(chosen);
        return MomentumAssembler<Scheme>(problem, axis, fields, system, from_faces).run();
      },
      scheme);
}

}  // namespace

ScaledResidual assemble_momentum(const MomentumProblem& problem, const ConvectionScheme& scheme, int axis,
                                 GasFields& fields, StencilSystem& system) {
  return assemble(problem, scheme, axis, fields, system, true);
}

ScaledResidual detail::assemble_momentum_node_by_node(const MomentumProblem& problem, const ConvectionScheme& scheme,
                                                      int axis, GasFields& fields, StencilSystem& system) {
  return assemble(problem, scheme, axis, fields, system, false);
}

void apply_fixed_velocities(const grid::StructuredGrid& grid, const BoundarySet& bc, int axis, GasFields& f) {
  const FaceLayout layout(grid.cells(), axis);
  const int last = layout.dims[axis] - 1;
  for (int k = 0; k < layout.dims[2]; ++k)
    for (int j = 0; j < layout.dims[1]; ++j)
      for (int i = 0; i < layout.dims[0]; ++i) {
        Index3 q{i, j, k};
        const int m = q[axis];
        if (m != 0 && m != last) continue;
        if (m == last && is_outlet_face(grid, bc, axis, m)) continue;
        Real value = 0;
        if (axis == 2 && m == 0 && bc.has_inlet()) {
          q[2] = 0;
          value = bc.side(2, 0).superficial_velocity * inlet_face_fraction(grid, bc.side(2, 0), i, j) /
                  f.void_fraction[cell_linear(grid.cells(), q)];
          q[2] = m;
        }
        f.velocity[axis][layout.linear(q)] = value;
      }
}

InterphaseForce interphase_force(const grid::StructuredGrid& grid, const BoundarySet& bc, const InterphaseSource& source,
                                 const GasFields& f) {
  InterphaseForce total;
  if (!source.active()) return total;
  const Index3& cells = grid.cells();
  const Real half_volume = 0.5 * grid.cell_volume();
  for (int a = 0; a < 3; ++a) {
    const FaceLayout layout(cells, a);
    const int last = layout.dims[a] - 1;
    for (int k = 0; k < layout.dims[2]; ++k)
      for (int j = 0; j < layout.dims[1]; ++j)
        for (int i = 0; i < layout.dims[0]; ++i) {
          const Index3 q{i, j, k};
          const int m = q[a];
          const bool has_equation = !((m == 0 || m == last) && !is_outlet_face(grid, bc, a, m));
          const Real u = f.velocity[a][layout.linear(q)];
          Index3 c = q;
          // Half of each adjacent cell, as assemble_momentum takes it; the face's u stands for its half.
          for (const int side : {m - 1, m}) {
            if (side < 0 || side >= cells[a]) continue;
            c[a] = side;
            const std::size_t n = cell_linear(cells, c);
            const Real part = half_volume * (source.explicit_force[a][n] - source.implicit_coefficient[n] * u);
            total.deposited[a] += part;
            if (has_equation) total.taken_in[a] += part;
          }
        }
  }
  return total;
}

}  // namespace cfddem::gas
