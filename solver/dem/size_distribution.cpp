#include "solver/dem/size_distribution.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <string>

#include <fmt/format.h>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"

namespace cfddem::dem {

using core::InputError;

namespace {
constexpr std::size_t kMaxRows = 10'000'000;

double number_in(const std::string& text, const std::string& where, const char* column) {
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
    throw InputError(fmt::format("{} {}", where, column), text, "must be a finite number");
  if (!(v > 0)) throw InputError(fmt::format("{} {}", where, column), text, "must be positive");
  return v;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}
}  // namespace

SizeDistribution size_distribution(std::vector<double> diameters, std::vector<double> weights) {
  std::map<double, double> by_size;
  for (std::size_t i = 0; i < diameters.size(); ++i) by_size[diameters[i]] += weights[i];
  SizeDistribution s;
  s.rows = diameters.size();
  double total = 0, d2 = 0, d3 = 0;
  for (const auto& [d, n] : by_size) total += n;
  for (const auto& [d, n] : by_size) {
    s.diameters.push_back(d);
    s.number.push_back(n / total);
    d2 += n * d * d;
    d3 += n * d * d * d;
  }
  s.d_min = s.diameters.front();
  s.d_max = s.diameters.back();
  s.sauter_mean = d3 / d2;
  double mass = 0;
  for (std::size_t i = 0; i < s.diameters.size(); ++i) {
    mass += s.number[i] * std::pow(s.diameters[i], 3) / (d3 / total);
    if (mass >= 0.5 * (1 - 1e-12)) {
      s.mass_median = s.diameters[i];
      break;
    }
  }
  return s;
}

SizeDistribution read_size_distribution(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError("--dp-file", file.string(), "must be a readable file");
  std::ifstream in(file);
  std::string line;
  std::size_t line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    header = core::split_csv_record(line, fmt::format("{}:{}", file.string(), line_no));
    break;
  }
  const std::string at = fmt::format("{}:{}", file.string(), line_no);
  const int radius = column(header, "radius"), diameter = column(header, "diameter");
  const int by_number = column(header, "number_fraction"), by_mass = column(header, "mass_fraction");
  if ((radius < 0) == (diameter < 0))
    throw InputError(at, line, "must name a radius column (a bed) or a diameter column (a table), not both or neither");
  if (by_number >= 0 && by_mass >= 0) throw InputError(at, line, "must give number_fraction or mass_fraction, not both");
  std::vector<double> d, w;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::string where = fmt::format("{}:{}", file.string(), line_no);
    if (d.size() == kMaxRows) throw InputError(where, file.string(), fmt::format("is a row beyond the {} read", kMaxRows));
    const auto f = core::split_csv_record(line, where);
    if (f.size() != header.size()) throw InputError(where, line, fmt::format("must have {} fields", header.size()));
    const double size = radius >= 0 ? 2 * number_in(f[static_cast<std::size_t>(radius)], where, "radius")
                                     : number_in(f[static_cast<std::size_t>(diameter)], where, "diameter");
    double weight = 1;
    if (by_number >= 0) weight = number_in(f[static_cast<std::size_t>(by_number)], where, "number_fraction");
    if (by_mass >= 0) weight = number_in(f[static_cast<std::size_t>(by_mass)], where, "mass_fraction") / std::pow(size, 3);
    d.push_back(size);
    w.push_back(weight);
  }
  if (d.empty()) throw InputError("--dp-file", file.string(), "holds no diameters");
  return size_distribution(std::move(d), std::move(w));
}

std::vector<double> particle_diameters(const SizeDistribution& s, int count, std::uint64_t seed) {
  const std::size_t sizes = s.diameters.size();
  std::vector<long> n(sizes);
  std::vector<double> remainder(sizes);
  long given = 0;
  for (std::size_t k = 0; k < sizes; ++k) {
    const double exact = s.number[k] * count;
    n[k] = static_cast<long>(std::floor(exact));
    remainder[k] = exact - static_cast<double>(n[k]);
    given += n[k];
  }
  // The sizes with the largest remainders get one more each, ties to the smaller size.
  std::vector<std::size_t> by_remainder(sizes);
  std::iota(by_remainder.begin(), by_remainder.end(), std::size_t{0});
  std::stable_sort(by_remainder.begin(), by_remainder.end(),
                   [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t r = 0; given < count; ++r, ++given) ++n[by_remainder[r % sizes]];
  std::vector<double> d;
  d.reserve(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < sizes; ++k) d.insert(d.end(), static_cast<std::size_t>(n[k]), s.diameters[k]);
  std::mt19937_64 rng(seed);
  std::shuffle(d.begin(), d.end(), rng);
  return d;
}

double mean_particle_mass(const SizeDistribution& s, double density) {
  double m = 0;
  for (std::size_t k = 0; k < s.diameters.size(); ++k) m += s.number[k] * std::pow(s.diameters[k], 3);
  return density * M_PI / 6.0 * m;
}

}  // namespace cfddem::dem
