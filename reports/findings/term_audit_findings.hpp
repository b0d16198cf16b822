#pragma once
// The term audit of the seed's Appendices A and B (campaign 6): how large the viscous-stress force is
// against drag and the pressure-gradient force on a tracked particle, and the rolling-resistance
// torque against the tangential torque, from the tracked_* columns of series.csv
// (solver/simulation/tracked_particle_probe.hpp), and which terms a scene can drop.
#include <array>
#include <string>
#include <vector>

#include "reports/findings/campaign_findings.hpp"

namespace cfddem::findings {

// A term is negligible when its mean magnitude is below this fraction of the term it is compared to.
inline constexpr double kDroppableRatio = 1e-2;
// The rolling friction coefficients of the seed's Fig. B1.
inline constexpr std::array<double, 3> kSeedRollingCoefficients{0.013, 0.065, 0.13};

struct TermStatistics {
  double mean = 0, max = 0;  // of the magnitude over the statistics window; NaN with no samples
};
TermStatistics term_statistics(const std::vector<double>& values);

// The tracked particle's normalised terms (forces by m g, torques by m g r) over the window.
struct TrackedTerms {
  TermStatistics drag, pressure_gradient, viscous_stress, tangential_torque, rolling_torque_per_mu;
};

struct TermVerdict {
  std::string term, against;
  double ratio;     // mean of the term / mean of what it is compared to (NaN when that is zero)
  bool droppable;   // ratio < kDroppableRatio
  std::string line; // "the viscous-stress force is 1e-04 of drag: the scene can drop it"
};
TermVerdict verdict(const std::string& term, const std::string& against, double ratio);

// Viscous stress against drag and against the pressure-gradient force; the rolling torque at each of
// kSeedRollingCoefficients (mu_r times the torque per unit mu_r) against the tangential torque.
std::vector<TermVerdict> audit_verdicts(const TrackedTerms& terms);

CampaignFindings term_audit_findings(const CampaignContext& context);

}  // namespace cfddem::findings
