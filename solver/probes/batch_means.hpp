#pragma once
// Confidence intervals of time averages by non-overlapping batch means (Schmeiser 1982, "Batch size
// effects in the analysis of simulation output", Operations Research 30: 556-568; Law, "Simulation
// Modeling and Analysis", section 9.5.3): the samples are cut into B consecutive batches of m; once m
// outlasts the signal's correlation, the batch means are nearly independent and normal, so
//   half-width = t_{(1+level)/2, B-1} s_B sqrt(m / n),
// s_B the SD of the batch means and n every sample taken (the partial last batch counts in the mean,
// not in s_B). The batch size doubles whenever 2B batches are complete (adjacent pairs merged), so a
// run of any length, extended or not, ends with B to 2B - 1 complete batches; Schmeiser's advice is
// 10 to 30. Used where a run cannot keep its series (every point of a probe line or plane); the
// studies estimate a kept series by its integrated autocorrelation time instead
// (studies/signal/estimate.hpp).
#include <cstdint>
#include <utility>
#include <vector>

#include "solver/core/state_archive.hpp"
#include "solver/core/types.hpp"

namespace cfddem::probes {

using core::Real;

class BatchMeans {
 public:
  // `quantities` values per sample; at least `min_batches` (>= 2) complete batches once that many
  // samples have been taken.
  explicit BatchMeans(std::size_t quantities, int min_batches = 10);

  void add(const std::vector<Real>& values);  // one sample: `quantities` values

  std::size_t quantities() const noexcept { return quantities_; }
  std::uint64_t samples() const noexcept { return samples_; }
  std::uint64_t batch_size() const noexcept { return batch_size_; }
  int complete_batches() const noexcept { return static_cast<int>(batches_.size() / quantities_); }
  Real mean(std::size_t quantity) const;                  // over every sample
  Real batch_mean(int batch, std::size_t quantity) const;  // of a complete batch

  void save_state(core::StateWriter& out) const;
  void load_state(core::StateReader& in);
  static void skip_state(core::StateReader& in);  // reads past a saved one of any size

 private:
  std::size_t quantities_;
  int min_batches_;
  std::uint64_t samples_ = 0;
  std::uint64_t batch_size_ = 1;
  std::uint64_t in_current_ = 0;  // samples in the partial batch
  std::vector<Real> total_;       // sums over every sample
  std::vector<Real> current_;     // sums of the partial batch
  std::vector<Real> batches_;     // sums of the complete batches, batch-major

  void complete_batch();
};

// Half-width of the interval at `level` of a linear combination sum_k c_k mean(q_k) of the
// quantities' means, by the batch means of the same combination; NaN with fewer than two complete
// batches. A smooth function of the means (a ratio, a speed) takes its gradient at the means as the
// coefficients (delta method).
Real half_width(const BatchMeans& batches, const std::vector<std::pair<std::size_t, Real>>& coefficients,
                Real level = 0.95);

}  // namespace cfddem::probes
