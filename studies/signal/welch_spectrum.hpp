#pragma once
// Power spectral density by Welch's method (Welch 1967): mean-removed segments, Hann
// window, one-sided density scaled so that its integral over frequency is the variance.
// The FFT is Eigen's (unsupported/Eigen/FFT), any segment length.
#include <cstddef>
#include <vector>

namespace cfddem::signal {

struct WelchOptions {
  // Samples per segment; 0 picks n/2, three half-overlapping segments: a 5 s window then
  // resolves 0.4 Hz, fine enough for bubbling frequencies of 1-5 Hz.
  std::size_t segment_length = 0;
  double overlap = 0.5;  // fraction of a segment shared with the next, [0, 1)
};

struct PowerSpectrum {
  std::vector<double> frequency;  // Hz, 0 .. fs/2
  std::vector<double> density;    // units^2 / Hz
  double resolution;              // Hz between bins, fs / segment_length
  std::size_t segments;
  std::size_t segment_length;
};

// `values` uniformly sampled at `sample_rate` Hz.
PowerSpectrum welch_spectrum(const std::vector<double>& values, double sample_rate, WelchOptions options = {});

struct Peak {
  double frequency;  // Hz, refined by a parabola through the log densities of the largest bin and its neighbours
  double density;
};

// The largest peak at or above `min_frequency` (the DC bin is never a peak).
Peak dominant_peak(const PowerSpectrum& spectrum, double min_frequency = 0.0);

// Integral of the density over frequency (trapezoid-free: sum times resolution).
double total_power(const PowerSpectrum& spectrum);

}  // namespace cfddem::signal
