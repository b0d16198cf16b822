#include "studies/signal/frequency_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/signal/summary.hpp"
#include "studies/signal/welch_spectrum.hpp"

namespace cfddem::signal {

std::size_t segments_for(const std::vector<double>& values, double sample_rate) {
  const std::size_t most = values.size() / 8;
  if (most < kFewestSegments) return kFewestSegments;  // too short: the estimate refuses it
  const PowerSpectrum spectrum = welch_spectrum(values, sample_rate);
  const double f = dominant_peak(spectrum, 0.5 * spectrum.resolution).frequency;
  const double window = static_cast<double>(values.size()) / sample_rate;
  const double periods = window * f;
  double k = std::floor(periods / kPeriodsPerSegment);
  if (!(k > static_cast<double>(kFewestSegments))) {
    const bool four_fit = periods >= kFewestPeriodsPerSegment * static_cast<double>(kFewestSegments);
    k = four_fit ? static_cast<double>(kFewestSegments) : std::max(2.0, std::floor(periods / kFewestPeriodsPerSegment));
  }
  return std::min(most, static_cast<std::size_t>(k));
}

FrequencyEstimate dominant_frequency_with_uncertainty(const std::vector<double>& values, double sample_rate,
                                                      std::size_t segments, double min_frequency) {
  if (segments == 0) segments = segments_for(values, sample_rate);
  if (segments < 2 || values.size() / std::max<std::size_t>(segments, 1) < 8)
    throw std::invalid_argument("dominant_frequency_with_uncertainty: needs 2 or more segments of 8 or more samples");
  const std::size_t length = values.size() / segments;
  if (min_frequency < 0) min_frequency = 0.5 * sample_rate / static_cast<double>(length);
  FrequencyEstimate out;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::vector<double> part(values.begin() + static_cast<long>(s * length),
                                   values.begin() + static_cast<long>((s + 1) * length));
    const PowerSpectrum spectrum = welch_spectrum(part, sample_rate, {length, 0.0});
    out.resolution = spectrum.resolution;
    out.segment_peaks.push_back(dominant_peak(spectrum, min_frequency).frequency);
  }
  const double k = static_cast<double>(segments);
  const Summary peaks = summarize(out.segment_peaks);
  out.frequency = {peaks.mean, peaks.standard_deviation / std::sqrt(k), k};
  return out;
}

}  // namespace cfddem::signal
