#include "solver/probes/batch_means.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/core/input_error.hpp"
#include "solver/core/quantiles.hpp"

namespace cfddem::probes {

BatchMeans::BatchMeans(std::size_t quantities, int min_batches)
    : quantities_(quantities), min_batches_(min_batches), total_(quantities, 0.0), current_(quantities, 0.0) {
  if (quantities == 0 || min_batches < 2) throw std::invalid_argument("BatchMeans: needs a quantity and two batches");
  batches_.reserve(2 * static_cast<std::size_t>(min_batches) * quantities);
}

void BatchMeans::add(const std::vector<Real>& values) {
  if (values.size() != quantities_) throw std::invalid_argument("BatchMeans::add: wrong number of values");
  for (std::size_t q = 0; q < quantities_; ++q) {
    total_[q] += values[q];
    current_[q] += values[q];
  }
  ++samples_;
  if (++in_current_ == batch_size_) complete_batch();
}

void BatchMeans::complete_batch() {
  batches_.insert(batches_.end(), current_.begin(), current_.end());
  current_.assign(quantities_, 0.0);
  in_current_ = 0;
  if (complete_batches() < 2 * min_batches_) return;
  // 2B batches of m become B of 2m: batch b is the sum of the old 2b and 2b + 1.
  for (int b = 0; b < min_batches_; ++b)
    for (std::size_t q = 0; q < quantities_; ++q)
      batches_[b * quantities_ + q] = batches_[2 * b * quantities_ + q] + batches_[(2 * b + 1) * quantities_ + q];
  batches_.resize(static_cast<std::size_t>(min_batches_) * quantities_);
  batch_size_ *= 2;
}

Real BatchMeans::mean(std::size_t q) const { return total_.at(q) / static_cast<Real>(samples_); }

Real BatchMeans::batch_mean(int b, std::size_t q) const {
  return batches_.at(static_cast<std::size_t>(b) * quantities_ + q) / static_cast<Real>(batch_size_);
}

void BatchMeans::save_state(core::StateWriter& out) const {
  out.section("probes.batch_means");
  out.value(static_cast<std::uint64_t>(quantities_));
  out.value(samples_);
  out.value(batch_size_);
  out.value(in_current_);
  out.values(total_);
  out.values(current_);
  out.values(batches_);
}

void BatchMeans::load_state(core::StateReader& in) {
  in.section("probes.batch_means");
  if (in.value<std::uint64_t>() != quantities_)
    throw core::InputError(in.source(), "probe batch means", "hold another number of quantities than this scene's probes");
  samples_ = in.value<std::uint64_t>();
  batch_size_ = in.value<std::uint64_t>();
  in_current_ = in.value<std::uint64_t>();
  const auto q = static_cast<long>(quantities_);
  in.values(total_, "probe batch means", q);
  in.values(current_, "probe batch means", q);
  in.values(batches_, "probe batch means");
  if (batches_.size() % quantities_ != 0 || batch_size_ == 0 || in_current_ >= batch_size_)
    throw core::InputError(in.source(), "probe batch means", "are damaged");
}

void BatchMeans::skip_state(core::StateReader& in) {
  in.section("probes.batch_means");
  for (int k = 0; k < 4; ++k) (void)in.value<std::uint64_t>();
  std::vector<Real> values;
  for (int k = 0; k < 3; ++k) in.values(values, "probe batch means");
}

Real half_width(const BatchMeans& batches, const std::vector<std::pair<std::size_t, Real>>& coefficients, Real level) {
  const int count = batches.complete_batches();
  if (count < 2) return std::numeric_limits<Real>::quiet_NaN();
  std::vector<Real> z(count, 0.0);
  Real mean = 0;
  for (int b = 0; b < count; ++b) {
    for (const auto& [q, c] : coefficients) z[b] += c * batches.batch_mean(b, q);
    mean += z[b];
  }
  mean /= count;
  Real square = 0;
  for (const Real v : z) square += (v - mean) * (v - mean);
  const Real sd = std::sqrt(square / (count - 1));
  const Real m = static_cast<Real>(batches.batch_size()), n = static_cast<Real>(batches.samples());
  return core::student_t_quantile(0.5 * (1 + level), count - 1) * sd * std::sqrt(m / n);
}

}  // namespace cfddem::probes
