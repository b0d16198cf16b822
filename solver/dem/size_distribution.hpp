#pragma once
// A particle size distribution (cfddem-advise and cfddem settle --dp-file): the diameters of a bed
// CSV (a radius column, as `cfddem settle` writes), or a table of diameters with their number or
// mass fractions. Which diameter a criterion uses: the seed's bed is monodisperse, and for
// mixtures it used the largest; PCM fails first where the largest particles fill a cell, so the
// conservative choice for the void-fraction criteria (PCM and the lower limit) is d_max. The
// Sauter mean d_32 (the drag-equivalent diameter of a mixture) and the mass median d_50 are
// reported beside it so that a user sees how much the choice matters.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace cfddem::dem {

struct SizeDistribution {
  std::vector<double> diameters;  // m, sorted ascending, distinct
  std::vector<double> number;     // number fraction of each, summing to 1
  std::size_t rows = 0;           // as read
  double d_max = 0, d_min = 0;
  double sauter_mean = 0;         // d_32 = sum n d^3 / sum n d^2
  double mass_median = 0;         // d_50: the smallest diameter at which the cumulative mass reaches 1/2
};

// From diameters and number weights (any positive scale).
SizeDistribution size_distribution(std::vector<double> diameters, std::vector<double> number_weights);

// Reads FILE: a header naming either `radius` (a bed: one particle per row), or `diameter` with
// `number_fraction` or `mass_fraction` (a table; fractions need not sum to 1, they are
// normalised), or `diameter` alone (one particle per row). '#' lines are comments. Lengths in
// metres. Throws core::InputError naming FILE:line for anything else.
SizeDistribution read_size_distribution(const std::filesystem::path& file);

// The diameters of `count` particles of the distribution: each size gets its number fraction of
// them, rounded by largest remainder (Hamilton's method: the counts sum to `count` and each is
// within one of count times its fraction), listed in an order shuffled with `seed`.
std::vector<double> particle_diameters(const SizeDistribution& s, int count, std::uint64_t seed);

// The mean mass of one particle of density rho, kg: sum of n_k rho pi d_k^3 / 6.
double mean_particle_mass(const SizeDistribution& s, double density);

}  // namespace cfddem::dem
