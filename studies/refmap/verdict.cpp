#include "studies/refmap/verdict.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace cfddem::refmap {

std::string_view to_string(Region region) { return region == Region::ideal ? "ideal" : "questionable"; }
std::string_view to_string(Method method) { return method == Method::pcm ? "pcm" : "analytical"; }

namespace {
Margin margin(std::string name, std::string quantity, double value, const Criterion& c) {
  return {std::move(name), std::move(quantity), value, c.value, c.band, value / c.value - 1.0,
          value >= c.value, std::abs(value - c.value) <= c.band + kEdgeSlack * c.value};
}
}  // namespace

bool Verdict::near_boundary() const {
  return std::any_of(margins.begin(), margins.end(), [](const Margin& m) { return m.in_band; });
}

bool in_white_region(const MapPoint& p, const Thresholds& t) {
  return p.cell_to_particle >= t.lower.value && p.domain_to_cell >= t.domain_resolution.value;
}

Verdict classify(const MapPoint& p, const Thresholds& t) {
  Verdict v{p, Region::ideal, {}, {}, {}};
  v.margins.push_back(margin("lower_limit", "S_c/d_p", p.cell_to_particle, t.lower));
  v.margins.push_back(margin("domain_resolution", "S_d/S_c", p.domain_to_cell, t.domain_resolution));
  v.margins.push_back(margin("pcm", "S_c/d_p", p.cell_to_particle, t.pcm));
  if (p.cell_to_particle < t.lower.value) {
    v.reasons.push_back(fmt::format(
        "S_c/d_p = {:.3g} < {}: too few particles per cell for the locally averaged CFD-DEM equations",
        p.cell_to_particle, t.lower.value));
  }
  if (p.domain_to_cell < t.domain_resolution.value) {
    v.reasons.push_back(fmt::format(
        "S_d/S_c = {:.3g} < {}: cells too coarse to resolve the meso-scale (bubble) structures",
        p.domain_to_cell, t.domain_resolution.value));
  }
  if (v.reasons.empty()) {
    v.methods.push_back(Method::analytical);
    if (p.cell_to_particle >= t.pcm.value) v.methods.push_back(Method::pcm);
  } else {
    v.region = Region::questionable;
  }
  return v;
}

MapPoint rounded(const MapPoint& p, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return {std::round(p.cell_to_particle * scale) / scale, std::round(p.domain_to_cell * scale) / scale};
}

}  // namespace cfddem::refmap
