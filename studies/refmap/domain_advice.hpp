#pragma once
// Advice for a domain and a particle size: the admissible cell sizes on the alpha curve
// of the reference map (seed Eq. 18-19), and what would have to give when there are none.
#include <optional>
#include <string>
#include <vector>

#include "solver/core/units.hpp"
#include "studies/refmap/criteria.hpp"
#include "studies/refmap/size_measures.hpp"

namespace cfddem::refmap {

// A length and the range it spans when its criterion moves across its error band.
struct BandedLength {
  double value;
  double band_low;
  double band_high;
};

// What is missing when a criterion cannot be met on this alpha curve.
struct Shortfall {
  std::string criterion;   // "domain_resolution", "lower_limit" or "pcm"
  std::string quantity;    // the ratio that falls short
  double best;             // the best value of it attainable while the other criterion holds
  double required;         // the criterion
  double relative;         // best / required - 1 (negative)
  std::string explanation; // one sentence, with the cell size it refers to
};

struct DomainAdvice {
  Dims dims;
  core::Length3 domain;
  double particle_diameter;
  double domain_size;  // S_d
  double alpha;        // S_d / d_p
  BandedLength cell_size_min;  // lower limit, S_c >= 1.63 d_p
  BandedLength cell_size_max;  // domain resolution, S_c <= S_d / 19.3
  BandedLength pcm_cell_size_min;  // S_c >= 3.82 d_p
  bool admissible;       // cell_size_min <= cell_size_max at the nominal criteria
  bool admissible_within_band;  // ... at the permissive band edges
  bool pcm_admissible;   // some admissible S_c is >= 3.82 d_p
  bool pcm_admissible_within_band;
  double alpha_min;      // alpha needed for any admissible cell (31.5 with the seed's criteria)
  double alpha_min_pcm;  // alpha needed for PCM (73.7)
  std::vector<Shortfall> shortfalls;  // why nothing (or no PCM) is admissible
};

DomainAdvice advise_domain(const core::Length3& domain, double particle_diameter, Dims dims,
                           const Thresholds& thresholds = kSeedThresholds);

}  // namespace cfddem::refmap
