#include "studies/advise/case_advice_output.hpp"

#include <fmt/format.h>

#include "studies/advise/advice_json.hpp"
#include "studies/plot/figure_number.hpp"
#include "studies/refmap/thresholds_file.hpp"

namespace cfddem::advise {

using nlohmann::json;

namespace {
std::string methods_of(const refmap::Verdict& v) {
  std::string out;
  for (const auto m : v.methods) out += (out.empty() ? "" : "+") + std::string(refmap::to_string(m));
  return out.empty() ? "none" : out;
}

json share_json(const RegionShare& s, const CaseAdvice& a) {
  return {{"cells", s.cells},
          {"cell_fraction", static_cast<double>(s.cells) / static_cast<double>(a.cells.size())},
          {"volume", s.volume},
          {"volume_fraction", s.volume / (a.ideal.volume + a.questionable.volume)}};
}

double percent(double part, double whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }
}  // namespace

json case_advice_json(const CaseAdvice& a) {
  json worst = json::array();
  for (const auto i : a.worst) {
    const CellVerdict& c = a.cells[i];
    json v = verdict_json(c.verdict);
    v["cell"] = c.cell;
    v["centroid"] = {c.centroid[0], c.centroid[1], c.centroid[2]};
    v["volume"] = c.volume;
    v["cell_size"] = c.cell_size;
    worst.push_back(v);
  }
  json out{{"tool", "cfddem-advise case"},
           {"case", a.request.source},
           {"format", a.format},
           {"particle_diameter", a.request.particle_diameter},
           {"dims", refmap::to_string(a.dims)},
           {"dims_reason", a.dims_reason},
           {"mesh_cells", a.mesh_cells},
           {"advised_cells", a.cells.size()},
           {"bounding_box", {{a.lower[0], a.lower[1], a.lower[2]}, {a.upper[0], a.upper[1], a.upper[2]}}},
           {"total_volume", a.total_volume},
           {"domain_size", a.domain_size},
           {"domain_size_source", a.request.domain ? "--domain" : "the mesh's volume"},
           {"cell_to_particle_range", {a.smallest_ratio, a.largest_ratio}},
           {"regions", {{"ideal", share_json(a.ideal, a)}, {"questionable", share_json(a.questionable, a)}}},
           {"failing", {{"lower_limit", a.below_lower_limit},
                        {"domain_resolution", a.coarser_than_domain_resolution},
                        {"pcm", a.pcm_not_allowed}}},
           {"methods_allowed", {{"analytical", a.analytical_allowed}, {"pcm", a.pcm_allowed}}},
           {"thresholds", refmap::thresholds_to_json(a.thresholds)},
           {"thresholds_source", a.thresholds_source},
           {"worst_cells", worst}};
  if (a.request.bed_height) out["bed_height"] = *a.request.bed_height;
  out["particle_diameter_source"] = a.request.diameter_source;
  if (!a.request.axes.empty()) out["axes"] = a.request.axes;
  out["notes"] = a.request.notes;
  return out;
}

std::string case_advice_text(const CaseAdvice& a) {
  using plot::figure_number;
  const double n = static_cast<double>(a.cells.size());
  const double volume = a.ideal.volume + a.questionable.volume;
  std::string s = fmt::format("Case {} ({}): {} cells{}, d_p = {:g} mm ({})\n", a.request.source, a.format, a.mesh_cells,
                              a.request.bed_height ? fmt::format(", {} with centroids at most {} m high", a.cells.size(),
                                                                 figure_number(*a.request.bed_height))
                                                   : std::string(),
                              a.request.particle_diameter * 1e3, a.request.diameter_source);
  if (!a.request.axes.empty()) s += fmt::format("Axes: {}\n", a.request.axes);
  for (const auto& note : a.request.notes) s += fmt::format("Note: {}\n", note);
  s += fmt::format("Sizes: {} ({})\n", refmap::to_string(a.dims), a.dims_reason);
  s += fmt::format("S_d = {} mm ({}); S_c/d_p from {} to {}\n", figure_number(a.domain_size * 1e3),
                   a.request.domain ? "--domain" : "volume-equivalent of the mesh", figure_number(a.smallest_ratio),
                   figure_number(a.largest_ratio));
  s += fmt::format("Ideal region: {} cells ({:.1f} % of cells, {:.1f} % of volume); questionable: {} ({:.1f} %, {:.1f} %)\n",
                   a.ideal.cells, percent(static_cast<double>(a.ideal.cells), n), percent(a.ideal.volume, volume),
                   a.questionable.cells, percent(static_cast<double>(a.questionable.cells), n),
                   percent(a.questionable.volume, volume));
  s += fmt::format("Below the lower limit S_c/d_p >= {}: {} cells; coarser than S_d/S_c >= {}: {}; PCM (S_c/d_p >= {}) "
                   "allowed in {} cells, the analytical method in {}\n",
                   figure_number(a.thresholds.lower.value), a.below_lower_limit,
                   figure_number(a.thresholds.domain_resolution.value), a.coarser_than_domain_resolution,
                   figure_number(a.thresholds.pcm.value), a.pcm_allowed, a.analytical_allowed);
  s += "Worst cells (smallest and largest S_c):\n";
  for (const auto i : a.worst) {
    const CellVerdict& c = a.cells[i];
    s += fmt::format("  cell {} at ({}, {}, {}) m: S_c/d_p = {}, S_d/S_c = {}, {}{}\n", c.cell,
                     figure_number(c.centroid[0]), figure_number(c.centroid[1]), figure_number(c.centroid[2]),
                     figure_number(c.verdict.point.cell_to_particle), figure_number(c.verdict.point.domain_to_cell),
                     refmap::to_string(c.verdict.region),
                     c.verdict.reasons.empty() ? std::string() : ": " + c.verdict.reasons.front());
  }
  s += fmt::format("Criteria: {}\n", a.thresholds_source);
  return s;
}

std::string case_cells_csv(const CaseAdvice& a) {
  std::string out = "cell,x,y,z,volume,S_c,S_c/d_p,S_d/S_c,region,methods\n";
  for (const CellVerdict& c : a.cells)
    out += fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{},{}\n", c.cell, c.centroid[0], c.centroid[1],
                       c.centroid[2], c.volume, c.cell_size, c.verdict.point.cell_to_particle,
                       c.verdict.point.domain_to_cell, refmap::to_string(c.verdict.region), methods_of(c.verdict));
  return out;
}

}  // namespace cfddem::advise
