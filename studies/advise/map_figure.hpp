#pragma once
// The reference map as a gnuplot script: the analog of the seed's Fig. 11 (alpha curves,
// grey questionable regions, solid where PCM is admissible, dashed where only the exact
// method is) with a user's domain and mesh on it, or the literature cases (Fig. 12).
#include <optional>
#include <string>
#include <vector>

#include "studies/advise/map_labels.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/literature_check.hpp"
#include "studies/refmap/size_measures.hpp"

namespace cfddem::advise {

struct LabelledPoint {
  refmap::MapPoint point;
  std::string label;
};

struct DomainCurve {
  double alpha;
  std::string label;
  std::vector<LabelledPoint> grids;  // grids drawn on the curve
  std::string grids_legend = "suggested grids";  // what the grids are: suggested, or the ones a campaign ran
};

struct MapFigure {
  std::string title;
  // Drawn in the seed's colour where a criterion equals the seed's (value and band), in the
  // measured colour where it does not.
  refmap::Thresholds thresholds = refmap::kSeedThresholds;
  std::vector<double> reference_alphas{40, 93, 180, 300, 450, 650};  // seed Fig. 11
  std::vector<DomainCurve> domains;
  std::optional<LabelledPoint> mesh;
  const refmap::LiteratureCheck* literature = nullptr;
};

std::string map_script(const MapFigure& figure);

// The labels map_script places and where (their boxes and what they avoid), for tests.
LabelLayout map_label_layout(const MapFigure& figure);

}  // namespace cfddem::advise
