#include "studies/advise/advice_request.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::advise {

namespace {

using core::InputError;
constexpr const char* kAxis = "xyz";

void resolve_dims(AdviceRequest& r, const std::string& text) {
  if (const auto d = parse_dims(text)) {
    r.dims = *d;
    r.dims_reason = fmt::format("--dims {}", text);
    return;
  }
  const bool one_cell_in_depth = r.cell && (*r.cell)[1] >= r.domain[1] * (1.0 - 1e-9);
  r.dims = one_cell_in_depth ? refmap::Dims::two_d : refmap::Dims::three_d;
  r.dims_reason = one_cell_in_depth
                      ? "auto: the mesh has one cell in depth (y), so area-based sizes as in the seed's Table 4"
                      : "auto: volume-based sizes (Eq. 14); use --dims 2d for a 2-D or pseudo-2-D model";
}

// Sizes CFD-DEM can model: particles of 0.1 um to 1 m (below, the gas is no continuum around them),
// and domains of at most 1e6 particle diameters along an axis. Outside, ratios lose their meaning
// and the printed advice its digits.
constexpr double kSmallestDiameter = 1e-7, kLargestDiameter = 1.0, kMostDiametersPerAxis = 1e6;

void check_physical(const AdviceRequest& r) {
  check_particle_diameter(r.particle_diameter);
  for (int i = 0; i < 3; ++i) {
    const double ratio = r.domain[i] / r.particle_diameter;
    if (!(ratio <= kMostDiametersPerAxis))
      throw InputError("--domain", fmt::format("{:g} m along {}", r.domain[i], kAxis[i]),
                       fmt::format("is {:.3g} particle diameters; the advice covers at most {:.0e} along an axis", ratio,
                                   kMostDiametersPerAxis));
  }
}

// The diameters of --dp or of --dp-file (exactly one of them), with the distribution when read.
std::optional<SizeDistribution> diameters_of(const RawAdviceArgs& raw, std::vector<double>& diameters) {
  if (!raw.dp_file.empty() && !raw.diameters.empty())
    throw InputError("--dp-file", raw.dp_file, "cannot be combined with --dp: give the sizes one way");
  if (raw.dp_file.empty()) {
    if (raw.diameters.empty()) throw InputError("--dp", "", "is required: the particle diameter, e.g. 1.545mm");
    diameters = parse_diameters(raw.diameters);
    return std::nullopt;
  }
  auto distribution = dem::read_size_distribution(raw.dp_file);
  diameters = distribution.diameters;
  return distribution;
}

}  // namespace

std::optional<refmap::Dims> parse_dims(const std::string& text) {
  if (text == "3d") return refmap::Dims::three_d;
  if (text == "2d") return refmap::Dims::two_d;
  if (text == "auto") return std::nullopt;
  throw InputError("--dims", text, "must be 3d, 2d or auto");
}

void check_particle_diameter(double d) {
  if (!(d >= kSmallestDiameter && d <= kLargestDiameter))
    throw InputError("--dp", fmt::format("{:g} m", d),
                     fmt::format("must lie in [{:g}, {:g}] m, the particle sizes CFD-DEM models", kSmallestDiameter, kLargestDiameter));
}

void check_coarse_grain(double k) {
  if (!(k >= 1 && k <= 100))
    throw InputError("--coarse-grain", fmt::format("{}", k), "must lie in [1, 100]: a parcel's diameter over the real particles'");
}

void read_particle_sizes(const RawAdviceArgs& raw, AdviceRequest& r) {
  r.distribution = diameters_of(raw, r.diameters);
  // Coarse graining (Sakai & Koshizuka 2009, Chem. Eng. Sci. 64, 533): the void fraction is mapped
  // from parcels of K d, so the criteria in S_c/d_p (PCM, the lower limit) take the parcel's
  // diameter; S_d/S_c, the meso-scale criterion, does not involve d_p.
  check_coarse_grain(raw.coarse_grain);
  r.coarse_grain = raw.coarse_grain;
  r.particle_diameter = r.coarse_grain * *std::max_element(r.diameters.begin(), r.diameters.end());
  check_particle_diameter(r.particle_diameter);
}

std::vector<double> parse_diameters(const std::vector<std::string>& given) {
  std::vector<double> out;
  for (const auto& text : given) {
    for (std::size_t begin = 0;;) {
      const std::size_t end = std::min(text.find(',', begin), text.size());
      const std::string item = text.substr(begin, end - begin);
      if (item.find_first_not_of(" \t") == std::string::npos)
        throw InputError("--dp", text, "has an empty item: diameters are separated by single commas");
      out.push_back(core::parse_length(item, "--dp"));
      if (end == text.size()) break;
      begin = end + 1;
    }
  }
  return out;
}

AdviceRequest parse_advice_request(const RawAdviceArgs& raw) {
  AdviceRequest r{};
  if (raw.domain.empty()) throw InputError("--domain", "", "is required: the domain as LXxLYxLZ, e.g. 90x8x500mm");
  r.domain = core::parse_length_triple(raw.domain, "--domain");
  read_particle_sizes(raw, r);
  check_physical(r);
  for (int i = 0; i < 3; ++i) {
    if (r.particle_diameter > r.domain[i]) {
      throw InputError("--dp", fmt::format("{:g} m", r.particle_diameter),
                       fmt::format("is larger than the domain along {} ({:g} m)", kAxis[i], r.domain[i]));
    }
  }
  if (!raw.cells.empty() && !raw.cell.empty()) {
    throw InputError("--cell", raw.cell, "cannot be combined with --cells: give the mesh one way");
  }
  if (!raw.cells.empty()) {
    const auto n = core::parse_count_triple(raw.cells, "--cells");
    r.cell_counts = n;
    r.cell = core::Length3{r.domain[0] / n[0], r.domain[1] / n[1], r.domain[2] / n[2]};
  } else if (!raw.cell.empty()) {
    const auto c = core::parse_length_triple(raw.cell, "--cell");
    for (int i = 0; i < 3; ++i) {
      if (c[i] > r.domain[i] * (1.0 + 1e-9)) {
        throw InputError("--cell", raw.cell,
                         fmt::format("is larger than the domain along {} ({:g} m > {:g} m)", kAxis[i], c[i], r.domain[i]));
      }
    }
    r.cell = c;
  }
  resolve_dims(r, raw.dims);
  return r;
}

}  // namespace cfddem::advise
