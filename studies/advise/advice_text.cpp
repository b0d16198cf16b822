#include "studies/advise/advice_text.hpp"

#include <fmt/format.h>

#include "solver/core/size_measure.hpp"

namespace cfddem::advise {

namespace {

constexpr double kMm = 1e3;

std::string methods_text(const refmap::Verdict& v) {
  if (v.methods.empty()) return "none (questionable region)";
  std::string s;
  for (const auto m : v.methods) s += (s.empty() ? "" : " or ") + std::string(refmap::to_string(m));
  return s;
}

std::string banded(const refmap::BandedLength& b) {
  return fmt::format("{:.3f} mm (error band {:.3f}-{:.3f})", b.value * kMm, b.band_low * kMm, b.band_high * kMm);
}

void interval(std::string& out, const refmap::DomainAdvice& a, const refmap::Thresholds& t) {
  if (!a.admissible) {
    out += fmt::format("No admissible cell size: alpha = {:.2f} < {:.2f} = {} x {} (the white region is empty)\n",
                       a.alpha, a.alpha_min, t.domain_resolution.value, t.lower.value);
    if (a.admissible_within_band) out += "  (within the error bands of the criteria an interval would open)\n";
    out += "What would have to give:\n";
    for (const auto& s : a.shortfalls) out += "  - " + s.explanation + "\n";
    return;
  }
  out += "Admissible cell size S_c (white region of the map):\n";
  out += fmt::format("  from {}  = {:.4g} d_p (lower limit)\n", banded(a.cell_size_min), t.lower.value);
  out += fmt::format("  to   {}  = S_d/{:.4g} (domain resolution)\n", banded(a.cell_size_max), t.domain_resolution.value);
  if (a.pcm_admissible) {
    out += fmt::format("PCM: admissible for S_c from {:.3f} to {:.3f} mm (S_c >= {:.4g} d_p); exact (analytical) "
                       "void fraction anywhere in the interval\n",
                       a.pcm_cell_size_min.value * kMm, a.cell_size_max.value * kMm, t.pcm.value);
  } else {
    out += fmt::format("PCM: admissible nowhere (needs S_c >= {:.4g} d_p = {:.3f} mm)", t.pcm.value,
                       a.pcm_cell_size_min.value * kMm);
    out += a.pcm_admissible_within_band ? ", though within the error bands it would be\n" : "\n";
    for (const auto& s : a.shortfalls) out += "  " + s.explanation + "\n";
  }
}

void grid_table(std::string& out, const std::vector<refmap::GridSuggestion>& grids, const std::string& title) {
  if (grids.empty()) return;
  out += title + "\n";
  out += fmt::format("  {:>5} {:>5} {:>5} {:>9}  {:<27} {:>8} {:>7} {:>7} {:>6}  {}\n", "nx", "ny", "nz", "cells",
                     "dx x dy x dz (mm)", "S_c(mm)", "S_c/d_p", "S_d/S_c", "aspect", "methods");
  for (const auto& g : grids) {
    const auto& p = g.verdict.point;
    out += fmt::format("  {:>5} {:>5} {:>5} {:>9}  {:<27} {:>8.3f} {:>7.3f} {:>7.2f} {:>6.2f}  {}{}\n", g.cells[0],
                       g.cells[1], g.cells[2], g.total_cells(),
                       fmt::format("{:.3f} x {:.3f} x {:.3f}", g.cell[0] * kMm, g.cell[1] * kMm, g.cell[2] * kMm),
                       g.cell_size * kMm, p.cell_to_particle, p.domain_to_cell, g.aspect, methods_text(g.verdict),
                       g.verdict.near_boundary() ? "  [in an error band]" : "");
  }
}

void domain_block(std::string& out, const refmap::DomainAdvice& a, const refmap::Thresholds& t) {
  out += fmt::format("  S_d   = {:.2f} mm\n  alpha = S_d/d_p = {:.2f}\n", a.domain_size * kMm, a.alpha);
  interval(out, a, t);
}

// A paragraph broken at spaces into lines of at most `width` characters, each ending in a newline.
std::string wrapped(const std::string& text, std::size_t width = 110) {
  std::string out, line;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find(' ', begin);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(begin, end - begin);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    begin = end + 1;
  }
  return out + line + "\n";
}

void mesh_block(std::string& out, const AdviceResult& r) {
  const auto& m = *r.mesh;
  const auto& p = m.verdict.point;
  if (r.request.cell_counts) {
    const auto& n = *r.request.cell_counts;
    out += fmt::format("\nMesh {} x {} x {} cells", n[0], n[1], n[2]);
  } else {
    out += "\nMesh";
  }
  out += fmt::format(": cell {:.4g} x {:.4g} x {:.4g} mm ({} sizes)\n", m.cell[0] * kMm, m.cell[1] * kMm,
                     m.cell[2] * kMm, refmap::to_string(m.dims));
  for (const auto& note : m.notes) out += "  note: " + note + "\n";
  out += fmt::format("  S_c = {:.3f} mm, S_c/d_p = {:.3f}, S_d/S_c = {:.2f}\n", m.cell_size * kMm, p.cell_to_particle,
                     p.domain_to_cell);
  if (m.dims == refmap::Dims::two_d) {
    const double s_c = core::effective_size(m.cell, core::SizeDims::three_d);
    const double s_d = core::effective_size(r.request.domain, core::SizeDims::three_d);
    out += fmt::format("  volume based (Eq. 14), as a sweep that also holds deeper grids measures it: S_c/d_p = {:.3f}, "
                       "S_d/S_c = {:.2f}\n",
                       s_c / r.request.particle_diameter, s_d / s_c);
  }
  out += fmt::format("  region: {}\n", refmap::to_string(m.verdict.region));
  for (const auto& reason : m.verdict.reasons) out += "    - " + reason + "\n";
  out += fmt::format("  methods (Eq. 19): {}\n", methods_text(m.verdict));
  out += "  margins:\n";
  for (const auto& g : m.verdict.margins) {
    out += fmt::format("    {:<18} {} >= {:<5}: {:>+7.1f} %{}{}\n", g.name, g.quantity, g.threshold, g.relative * 100.0,
                       g.satisfied ? "" : " (not met)",
                       g.in_band ? fmt::format("  [inside the error band {:.4g}+-{:.2g}: the verdict is uncertain]",
                                               g.threshold, g.band)
                                 : "");
  }
}

}  // namespace

std::string criteria_line(const refmap::Thresholds& t, const std::string& source) {
  return fmt::format("Criteria: S_c/d_p >= {:.4g}+-{:.2g}, S_d/S_c >= {:.4g}+-{:.2g}, PCM from S_c/d_p >= {:.4g}+-{:.2g} ({})\n",
                     t.lower.value, t.lower.band, t.domain_resolution.value, t.domain_resolution.band, t.pcm.value,
                     t.pcm.band, source);
}

// What the choice of diameter would change: the bounds of the white region and PCM's in S_c, and the
// mesh's S_c/d, under d_max (used), d_32 and d_50 (each times the coarse-grain factor).
void distribution_block(std::string& out, const AdviceResult& r) {
  const auto& q = r.request;
  const auto& d = *q.distribution;
  out += fmt::format("\nSize distribution: {} rows, {} sizes from {:.4g} to {:.4g} mm; Sauter mean d_32 = {:.4g} mm, mass "
                     "median d_50 = {:.4g} mm.\nThe criteria use d_max (PCM fails first where the largest particles fill "
                     "a cell); under the others:\n",
                     d.rows, d.diameters.size(), d.d_min * kMm, d.d_max * kMm, d.sauter_mean * kMm, d.mass_median * kMm);
  const auto& t = r.thresholds;
  out += "  diameter          d [mm]  S_c from [mm]  PCM from S_c [mm]";
  out += r.mesh ? "  mesh S_c/d\n" : "\n";
  for (const auto& [name, size] : {std::pair{"d_max (used)", d.d_max}, std::pair{"d_32", d.sauter_mean},
                                   std::pair{"d_50", d.mass_median}}) {
    const double parcel = q.coarse_grain * size;
    out += fmt::format("  {:<16} {:>7.4g}  {:>13.4g}  {:>17.4g}", name, parcel * kMm, t.lower.value * parcel * kMm,
                       t.pcm.value * parcel * kMm);
    out += r.mesh ? fmt::format("  {:>10.4g}\n", r.mesh->cell_size / parcel) : "\n";
  }
}

std::string advice_text(const AdviceResult& r) {
  const auto& q = r.request;
  const auto& a = r.domain;
  std::string out = "Reference map of Peng et al., AIChE J 60 (2014) 2000, Eq. 16-19\n";
  out += criteria_line(r.thresholds, r.thresholds_source);
  out += fmt::format("Domain {:.4g} x {:.4g} x {:.4g} mm, d_p = {:.4g} mm", q.domain[0] * kMm, q.domain[1] * kMm,
                     q.domain[2] * kMm, q.particle_diameter * kMm);
  out += q.coarse_grain > 1 ? fmt::format(" (parcels of {:g} x {:.4g} mm)", q.coarse_grain, q.particle_diameter / q.coarse_grain * kMm)
                            : "";
  out += q.diameters.size() > 1 ? fmt::format(" (the largest of {} diameters, as the seed did for mixtures)",
                                              q.diameters.size())
                                : "";
  if (q.distribution) distribution_block(out, r);
  out += fmt::format("\nSizes: {} ({})\n", a.dims == refmap::Dims::three_d ? "3-D, volume based" : "2-D, area based",
                     q.dims_reason);
  domain_block(out, a, r.thresholds);
  grid_table(out, r.grids,
             a.dims == refmap::Dims::three_d ? "Grids inside, near-cubic cells, coarse to fine:"
                                             : "Grids inside, one cell in depth, coarse to fine:");
  if (!r.pseudo_2d && a.dims == refmap::Dims::three_d) out += "\n" + wrapped("No pseudo-2-D variant: " + r.pseudo_2d_refusal);
  if (r.pseudo_2d) {
    out += "\nPseudo-2-D variant: one cell in depth, area-based sizes as in the seed's Table 4. The right reading when the\n"
           "model resolves no flow across the depth (a bed a few particles thick, meshed one cell deep); a sweep that\n"
           "also holds deeper grids keeps the volume-based sizes above, as the seed measured its reference bed\n";
    domain_block(out, *r.pseudo_2d, r.thresholds);
    grid_table(out, r.pseudo_2d_grids, "Grids inside, one cell in depth, coarse to fine:");
  }
  if (r.mesh) mesh_block(out, r);
  return out;
}

}  // namespace cfddem::advise
