#include "solver/bench/scaled_bed.hpp"

#include <cmath>

namespace cfddem::bench {

ScaledBed scaled_bed(const dem::Particles& bed, const dem::Vec3& box, double scale) {
  const int copies = scale > 1.0 ? static_cast<int>(std::lround(scale)) : 1;
  ScaledBed s{{}, scale > 1.0 ? copies * box[0] : scale * box[0]};
  for (int c = 0; c < copies; ++c)
    for (std::size_t i = 0; i < bed.size(); ++i) {
      dem::Vec3 x = bed.position[i];
      x[0] += c * box[0];
      if (scale < 1.0 && x[0] + 0.99 * bed.radius[i] > s.width) continue;  // wholly inside the cut (1 % overlap)
      s.particles.add(x, dem::Vec3::Zero(), bed.radius[i], bed.density(i));
    }
  return s;
}

}  // namespace cfddem::bench
