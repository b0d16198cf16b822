#include "studies/signal/frequency_estimate.hpp"

#include <cmath>
#include <stdexcept>

#include "studies/signal/welch_spectrum.hpp"

namespace cfddem::signal {

FrequencyEstimate dominant_frequency_with_uncertainty(const std::vector<double>& values, double sample_rate,
                                                      std::size_t segments, double min_frequency) {
  if (segments < 2 || values.size() / std::max<std::size_t>(segments, 1) < 8)
    throw std::invalid_argument("dominant_frequency_with_uncertainty: needs 2 or more segments of 8 or more samples");
  const std::size_t length = values.size() / segments;
  FrequencyEstimate out;
  double sum = 0;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::vector<double> part(values.begin() + static_cast<long>(s * length),
                                   values.begin() + static_cast<long>((s + 1) * length));
    const PowerSpectrum spectrum = welch_spectrum(part, sample_rate, {length, 0.0});
    out.resolution = spectrum.resolution;
    out.segment_peaks.push_back(dominant_peak(spectrum, min_frequency).frequency);
    sum += out.segment_peaks.back();
  }
  const double k = static_cast<double>(segments);
  const double mean = sum / k;
  double squares = 0;
  for (const double f : out.segment_peaks) squares += (f - mean) * (f - mean);
  out.frequency = {mean, std::sqrt(squares / (k - 1) / k), k};
  return out;
}

}  // namespace cfddem::signal
