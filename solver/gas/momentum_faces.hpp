#pragma once
// The convective terms through the faces between the momentum nodes of one axis a
// (momentum_assembly.hpp): per direction b, the face between node n and n + s_b, stored at n,
// carries the mass flux F along +b and the scheme's deferred correction
// phi_scheme - phi_upwind (0 where the far-upwind node lies outside the layout). A face serves
// both its nodes, the lower one's high side (flux out F) and the upper one's low side (flux out
// -F, the same correction: the upwind, downwind and far-upwind nodes are those of the face), so
// the node loop reads each once instead of computing it twice: 1.7-1.8 times faster with QUICK
// (reports/generated/gas/momentum_faces/). The values are those the node loop computes (the same
// operations in the same order; the correction 0 where the flux is exactly 0, which the node
// multiplies by it), so the assembly is the same bit for bit (momentum_faces_test.cpp).
//
// Filled only where the node loop reads them: the faces of the nodes whose control volume spans
// both adjacent cells, 1 <= m <= n_a - 1 (m the node's index along a); along a, also the face
// between m = 0 and 1.
#include <algorithm>
#include <array>
#include <vector>

#include "solver/gas/face_layout.hpp"
#include "solver/gas/gas_fields.hpp"

namespace cfddem::gas {

struct MomentumFaces {
  std::array<std::vector<Real>, 3> flux;
  std::array<std::vector<Real>, 3> correction;  // only with a deferred correction (Scheme::active)
};

// The deferred correction (phi_scheme - phi_upwind) of the face between node n and n + step, as
// momentum_assembly.cpp's node loop computes it: the upwind node is n when the flux through it
// is positive, else n + step; the far-upwind node one step beyond it, if it exists (`far_below`:
// n - step does, `far_above`: n + 2 step does).
template <class Scheme>
inline Real face_correction(const Real* u, long n, long step, Real through, bool far_below, bool far_above) {
  if (through > 0) return far_below ? Scheme::face_value(u[n], u[n + step], u[n - step]) - u[n] : 0;
  if (through < 0) return far_above ? Scheme::face_value(u[n + step], u[n], u[n + 2 * step]) - u[n + step] : 0;
  return 0;
}

namespace detail {

// Faces [n0 + i_lo, n0 + i_hi] of a row of nodes along x whose far-upwind nodes exist or not
// alike: both candidates are computed and one selected, so the loop vectorises.
template <class Scheme, bool kFarBelow, bool kFarAbove>
void row_corrections(const Real* u, const Real* flux, Real* correction, long n0, int i_lo, int i_hi, long step) {
  for (int i = i_lo; i <= i_hi; ++i) {
    const long n = n0 + i;
    const Real forward = kFarBelow ? Scheme::face_value(u[n], u[n + step], u[n - step]) - u[n] : Real(0);
    const Real backward = kFarAbove ? Scheme::face_value(u[n + step], u[n], u[n + 2 * step]) - u[n + step] : Real(0);
    correction[n] = flux[n] > 0 ? forward : (flux[n] < 0 ? backward : Real(0));
  }
}

template <class Scheme>
void row_corrections(const Real* u, const Real* flux, Real* correction, long n0, int i_lo, int i_hi, long step,
                     bool far_below, bool far_above) {
  if (i_lo > i_hi) return;
  if (far_below && far_above)
    row_corrections<Scheme, true, true>(u, flux, correction, n0, i_lo, i_hi, step);
  else if (far_below)
    row_corrections<Scheme, true, false>(u, flux, correction, n0, i_lo, i_hi, step);
  else if (far_above)
    row_corrections<Scheme, false, true>(u, flux, correction, n0, i_lo, i_hi, step);
  else
    std::fill(correction + n0 + i_lo, correction + n0 + i_hi + 1, Real(0));
}

}  // namespace detail

// Fills `faces` for axis a from fields.mass_flux and fields.velocity[a] on layer k of the
// layout (z index k), on the calling thread.
template <class Scheme>
void fill_momentum_faces(const FaceLayout& layout, const std::array<FaceLayout, 3>& flux_layouts, const GasFields& f,
                         int k, MomentumFaces& faces) {
  const int a = layout.axis;
  const Index3& dims = layout.dims;
  const Real* u = f.velocity[a].data();
  for (int b = 0; b < 3; ++b) {
    const long step = static_cast<long>(layout.stride[b]);
    const FaceLayout& lateral = flux_layouts[b];
    const Real* mass_flux = f.mass_flux[b].data();
    Real* flux = faces.flux[b].data();
    for (int j = 0; j < dims[1]; ++j) {
      // The row's nodes (i, j, k) with a face above them along b, of a volume that spans both
      // cells (along a, also m = 0): an interval of i, as x is one of the three axes.
      const Index3 row{0, j, k};
      int i_lo = 0, i_hi = dims[0] - 1;
      if (b == 0) i_hi = dims[0] - 2;
      else if (row[b] + 1 >= dims[b]) continue;
      const int m_lo = b == a ? 0 : 1;
      if (a == 0) {
        i_lo = std::max(i_lo, m_lo);
        i_hi = std::min(i_hi, dims[0] - 2);
      } else if (row[a] < m_lo || row[a] > dims[a] - 2) {
        continue;
      }
      if (i_lo > i_hi) continue;
      const long n0 = static_cast<long>(layout.linear(row));
      if (b == a) {
        const Real* along = f.mass_flux[a].data();
        for (int i = i_lo; i <= i_hi; ++i) flux[n0 + i] = Real(0.5) * (along[n0 + i] + along[n0 + i + step]);
      } else {
        // Half of each cell beside the node, below (m - 1) and above (m) along a; the face of
        // that cell on the node's high side along b. Along the row both move with i.
        Index3 c = row;
        c[b] = row[b] + 1;
        c[a] = row[a] - 1;
        const long below0 = static_cast<long>(c[0]) + static_cast<long>(lateral.stride[1]) * c[1] +
                            static_cast<long>(lateral.stride[2]) * c[2];
        const long above0 = below0 + static_cast<long>(lateral.stride[a]);
        for (int i = i_lo; i <= i_hi; ++i) {
          Real through = 0;
          through += Real(0.5) * mass_flux[below0 + i];
          through += Real(0.5) * mass_flux[above0 + i];
          flux[n0 + i] = through;
        }
      }
      if constexpr (Scheme::active) {
        Real* correction = faces.correction[b].data();
        if (b == 0) {  // the far-upwind nodes exist from i = 1 to dims - 3
          const int inner_lo = std::max(i_lo, 1), inner_hi = std::min(i_hi, dims[0] - 3);
          for (int i = i_lo; i <= i_hi && i < inner_lo; ++i)
            correction[n0 + i] = face_correction<Scheme>(u, n0 + i, step, flux[n0 + i], i >= 1, i + 2 < dims[0]);
          detail::row_corrections<Scheme>(u, flux, correction, n0, inner_lo, inner_hi, step, true, true);
          for (int i = std::max(inner_hi + 1, inner_lo); i <= i_hi; ++i)
            correction[n0 + i] = face_correction<Scheme>(u, n0 + i, step, flux[n0 + i], i >= 1, i + 2 < dims[0]);
        } else {
          detail::row_corrections<Scheme>(u, flux, correction, n0, i_lo, i_hi, step, row[b] >= 1, row[b] + 2 < dims[b]);
        }
      }
    }
  }
}

}  // namespace cfddem::gas
