#pragma once
// The three critical size ratios of Peng et al. (2014), AIChE J 60:2000, with the
// uncertainties the seed states (text before Eq. 16; solver/README.md section 2).
namespace cfddem::refmap {

// The criteria and their band edges are decimals (19.3 - 0.92 = 18.38); in binary the
// difference can land an ulp on the wrong side, so comparisons at a band edge allow
// this relative slack, which keeps the printed edges inside their band.
inline constexpr double kEdgeSlack = 1e-12;

// A critical ratio and the half-width of its error band.
struct Criterion {
  double value;
  double band;
  constexpr double low() const { return value - band; }
  constexpr double high() const { return value + band; }
};

// The thresholds the map is drawn with. The seed's are the default; a campaign can
// supply the ones it measured instead.
struct Thresholds {
  Criterion pcm;                // (S_c/d_p)_PCM: PCM is as good as the exact method above it
  Criterion domain_resolution;  // (S_d/S_c)_DR: meso-scale structures resolved above it
  Criterion lower;              // (S_c/d_p)_CFD-DEM: the averaging of the equations holds above it

  // Smallest alpha = S_d/d_p with any admissible cell (white region non-empty).
  constexpr double alpha_min() const { return domain_resolution.value * lower.value; }
  // Smallest alpha with a cell where PCM is admissible.
  constexpr double alpha_min_pcm() const { return domain_resolution.value * pcm.value; }
};

inline constexpr Thresholds kSeedThresholds{{3.82, 0.02}, {19.3, 0.92}, {1.63, 0.07}};

// Every criterion moved to the permissive edge of its band: what "inside within the
// error bands" means for a case near a boundary.
constexpr Thresholds relaxed(const Thresholds& t) {
  const auto edge = [](const Criterion& c) { return Criterion{c.low() * (1.0 - kEdgeSlack), 0.0}; };
  return {edge(t.pcm), edge(t.domain_resolution), edge(t.lower)};
}

}  // namespace cfddem::refmap
