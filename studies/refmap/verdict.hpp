#pragma once
// Where a point lies on the reference map and which void-fraction methods the seed's
// Eq. 19 allows there.
#include <string>
#include <string_view>
#include <vector>

#include "studies/refmap/criteria.hpp"
#include "studies/refmap/size_measures.hpp"

namespace cfddem::refmap {

enum class Region { ideal, questionable };
enum class Method { analytical, pcm };

std::string_view to_string(Region region);
std::string_view to_string(Method method);

// Distance of one map coordinate from one boundary.
struct Margin {
  std::string name;       // "lower_limit", "domain_resolution", "pcm"
  std::string quantity;   // "S_c/d_p" or "S_d/S_c"
  double value;           // the point's coordinate
  double threshold;       // the criterion
  double band;            // its half-width
  double relative;        // value / threshold - 1 (negative: the criterion is not met)
  bool satisfied;         // value >= threshold
  bool in_band;           // |value - threshold| <= band: the verdict could flip
};

struct Verdict {
  MapPoint point;
  Region region;
  std::vector<std::string> reasons;  // why questionable; empty when ideal
  std::vector<Method> methods;       // Eq. 19; empty outside the white region
  std::vector<Margin> margins;       // lower_limit, domain_resolution, pcm (in that order)
  bool near_boundary() const;        // any margin in its error band
};

Verdict classify(const MapPoint& point, const Thresholds& thresholds = kSeedThresholds);

// True when the point is in the white region of the map (criteria 2 and 3 met).
bool in_white_region(const MapPoint& point, const Thresholds& thresholds = kSeedThresholds);

// The point with both coordinates rounded half away from zero to `decimals` places, the
// precision at which the seed printed and compared its Table 4.
MapPoint rounded(const MapPoint& point, int decimals);

}  // namespace cfddem::refmap
