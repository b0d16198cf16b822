#include "studies/advise/advice_json.hpp"

#include "studies/refmap/thresholds_file.hpp"

namespace cfddem::advise {

using nlohmann::json;

namespace {

json banded(const refmap::BandedLength& b) { return json::array({b.band_low, b.band_high}); }

json domain_json(const refmap::DomainAdvice& a) {
  json shortfalls = json::array();
  for (const auto& s : a.shortfalls) {
    shortfalls.push_back({{"criterion", s.criterion}, {"quantity", s.quantity}, {"best", s.best},
                          {"required", s.required}, {"relative", s.relative}, {"explanation", s.explanation}});
  }
  return {{"dims", refmap::to_string(a.dims)},
          {"S_d", a.domain_size},
          {"alpha", a.alpha},
          {"admissible", a.admissible},
          {"admissible_within_band", a.admissible_within_band},
          {"cell_size_min", a.cell_size_min.value},
          {"cell_size_min_band", banded(a.cell_size_min)},
          {"cell_size_max", a.cell_size_max.value},
          {"cell_size_max_band", banded(a.cell_size_max)},
          {"pcm_admissible", a.pcm_admissible},
          {"pcm_admissible_within_band", a.pcm_admissible_within_band},
          {"pcm_cell_size_min", a.pcm_cell_size_min.value},
          {"alpha_min", a.alpha_min},
          {"alpha_min_pcm", a.alpha_min_pcm},
          {"shortfalls", shortfalls}};
}

json grids_json(const std::vector<refmap::GridSuggestion>& grids) {
  json out = json::array();
  for (const auto& g : grids) {
    json v = verdict_json(g.verdict);
    v["cells"] = g.cells;
    v["cell"] = g.cell;
    v["S_c"] = g.cell_size;
    v["aspect"] = g.aspect;
    v["total_cells"] = g.total_cells();
    out.push_back(v);
  }
  return out;
}

}  // namespace

json verdict_json(const refmap::Verdict& v) {
  json methods = json::array();
  for (const auto m : v.methods) methods.push_back(refmap::to_string(m));
  json margins = json::array();
  for (const auto& m : v.margins) {
    margins.push_back({{"criterion", m.name}, {"quantity", m.quantity}, {"value", m.value}, {"threshold", m.threshold},
                       {"band", m.band}, {"relative", m.relative}, {"satisfied", m.satisfied}, {"in_band", m.in_band}});
  }
  return {{"cell_to_particle", v.point.cell_to_particle},
          {"domain_to_cell", v.point.domain_to_cell},
          {"region", refmap::to_string(v.region)},
          {"reasons", v.reasons},
          {"methods", methods},
          {"margins", margins},
          {"near_boundary", v.near_boundary()}};
}

json advice_json(const AdviceResult& r) {
  const auto& q = r.request;
  json out = domain_json(r.domain);
  out["tool"] = "cfddem-advise";
  out["reference"] = "Peng et al., AIChE J 60 (2014) 2000-2018, Eq. 16-19";
  out["units"] = "SI (lengths in m)";
  out["dims_reason"] = q.dims_reason;
  out["domain"] = q.domain;
  out["particle_diameters"] = q.diameters;
  out["d_p"] = q.particle_diameter;
  out["coarse_grain"] = q.coarse_grain;
  if (q.distribution) {
    const auto& d = *q.distribution;
    out["size_distribution"] = {{"rows", d.rows},       {"sizes", d.diameters.size()}, {"d_min", d.d_min},
                                {"d_max", d.d_max},     {"d_32", d.sauter_mean},       {"d_50", d.mass_median},
                                {"criteria_use", "d_max"}};
  }
  out["thresholds"] = refmap::thresholds_to_json(r.thresholds);
  out["thresholds_source"] = r.thresholds_source;
  out["grids"] = grids_json(r.grids);
  if (r.pseudo_2d) {
    json p = domain_json(*r.pseudo_2d);
    p["grids"] = grids_json(r.pseudo_2d_grids);
    out["pseudo_2d"] = p;
  } else if (!r.pseudo_2d_refusal.empty()) {
    out["pseudo_2d_refusal"] = r.pseudo_2d_refusal;
  }
  if (r.mesh) {
    const auto& m = *r.mesh;
    json v = verdict_json(m.verdict);
    for (auto it = v.begin(); it != v.end(); ++it) out[it.key()] = it.value();
    out["S_c"] = m.cell_size;
    out["cell"] = m.cell;
    out["cells_per_axis"] = m.cells_per_axis;
    if (q.cell_counts) out["cells"] = *q.cell_counts;
    out["mesh_notes"] = m.notes;
  }
  return out;
}

}  // namespace cfddem::advise
