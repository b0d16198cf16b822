#pragma once
// Everything cfddem-advise says about a domain (and a mesh), computed once and then
// rendered as text, JSON or a figure.
#include <optional>
#include <string>
#include <vector>

#include "studies/advise/advice_request.hpp"
#include "studies/refmap/domain_advice.hpp"
#include "studies/refmap/grid_suggestions.hpp"
#include "studies/refmap/mesh_advice.hpp"

namespace cfddem::advise {

inline constexpr int kSuggestedGrids = 4;

struct AdviceResult {
  AdviceRequest request;
  refmap::Thresholds thresholds;
  std::string thresholds_source;  // "seed" or the file they came from
  refmap::DomainAdvice domain;
  std::vector<refmap::GridSuggestion> grids;
  // With 3-D sizes, the pseudo-2-D variant (one cell in depth, area-based sizes), when
  // one cell can span the depth: l_y no larger than the largest admissible in-plane cell.
  std::optional<refmap::DomainAdvice> pseudo_2d;
  std::vector<refmap::GridSuggestion> pseudo_2d_grids;
  // With 3-D sizes and no pseudo-2-D variant: why, in words that agree with `--dims 2d`.
  std::string pseudo_2d_refusal;
  std::optional<refmap::MeshAdvice> mesh;
};

inline constexpr const char* kSeedThresholdsSource = "seed (Peng et al. 2014)";

AdviceResult compute_advice(const AdviceRequest& request,
                            const refmap::Thresholds& thresholds = refmap::kSeedThresholds,
                            const std::string& thresholds_source = kSeedThresholdsSource);

}  // namespace cfddem::advise
