#include "studies/study/apriori_check.hpp"

#include <algorithm>
#include <array>

#include "studies/advise/packed_bed_output.hpp"
#include "studies/pcmcheck/packed_bed_check.hpp"

namespace cfddem::study {

using nlohmann::json;

std::optional<json> apriori_pcm_check(const campaign::CampaignSpec& spec, const std::vector<campaign::PlannedRun>& plan) {
  if (spec.study != "pcm_critical") return std::nullopt;
  std::vector<std::array<int, 3>> grids;
  std::string bed;
  core::Vec3 domain = core::Vec3::Zero();
  for (const auto& run : plan) {
    const auto& s = run.scene;
    const auto file = s.value(json::json_pointer("/particles/initial/bed_file"), std::string());
    if (s.value(json::json_pointer("/void_fraction/method"), std::string()) != "pcm" || file.empty()) continue;
    const auto cells = s.at(json::json_pointer("/grid/cells")).get<std::array<int, 3>>();
    const auto size = s.at(json::json_pointer("/domain/size")).get<std::array<double, 3>>();
    if (bed.empty()) bed = file, domain = {size[0], size[1], size[2]};
    // One bed and one box: the runs that share them.
    if (file != bed || domain != core::Vec3(size[0], size[1], size[2])) continue;
    if (std::find(grids.begin(), grids.end(), cells) == grids.end()) grids.push_back(cells);
  }
  if (grids.empty()) return std::nullopt;
  std::sort(grids.begin(), grids.end(), [](const auto& a, const auto& b) { return a[0] > b[0]; });  // finest first
  const auto check = pcmcheck::check_packed_bed_file(bed, domain, grids, refmap::Dims::three_d);
  auto out = advise::packed_bed_json(check, bed);
  out["tool"] = "cfddem-study run (the a-priori check of cfddem-advise packed-bed)";
  return out;
}

}  // namespace cfddem::study
