#pragma once
// The settled reference bed scaled in particle count at the same bed height, for the benchmarks'
// cost-growth records: `scale` < 1 keeps the particles wholly inside the first `scale` of the
// width, `scale` > 1 puts round(scale) copies side by side.
#include "solver/dem/particles.hpp"

namespace cfddem::bench {

struct ScaledBed {
  dem::Particles particles;
  double width;  // of the box holding them, m (the depth and height stay the reference box's)
};

// `box`: the size of the box the bed was settled in.
ScaledBed scaled_bed(const dem::Particles& bed, const dem::Vec3& box, double scale);

}  // namespace cfddem::bench
