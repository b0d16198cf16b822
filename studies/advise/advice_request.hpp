#pragma once
// What a user asked cfddem-advise, parsed from its command-line strings and checked
// before any work is done (every error names the flag, the value and the rule).
#include <optional>
#include <string>
#include <vector>

#include "solver/core/units.hpp"
#include "solver/dem/size_distribution.hpp"
#include "studies/refmap/size_measures.hpp"

namespace cfddem::advise {

using dem::SizeDistribution;

struct RawAdviceArgs {
  std::string domain;
  std::vector<std::string> diameters;
  std::string cells;
  std::string cell;
  std::string dims = "auto";
  std::string dp_file;       // a size distribution instead of --dp
  double coarse_grain = 1;   // parcels of K real particles' diameter
};

struct AdviceRequest {
  core::Length3 domain;
  std::vector<double> diameters;   // as given (--dp) or the distribution's distinct sizes (--dp-file)
  std::optional<SizeDistribution> distribution;
  double coarse_grain = 1;         // K: each parcel stands for particles of d / K
  double particle_diameter;        // what the criteria use: K d_max (the largest: the seed used it for mixtures)
  refmap::Dims dims;
  std::string dims_reason;
  std::optional<core::Length3> cell;       // the mesh to classify, as cell edges
  std::optional<core::Count3> cell_counts; // when the mesh was given by counts
};

AdviceRequest parse_advice_request(const RawAdviceArgs& raw);

// "1.5mm,2mm" (or several --dp): every item a length; an empty item ("1.5mm,") is refused, not dropped.
std::vector<double> parse_diameters(const std::vector<std::string>& given);

// --dims: "3d", "2d", or "auto" (none: the caller decides from the mesh); core::InputError otherwise.
std::optional<refmap::Dims> parse_dims(const std::string& text);

// --coarse-grain K: a parcel of K particle diameters, 1 <= K <= 100; core::InputError otherwise.
void check_coarse_grain(double k);

// A diameter CFD-DEM models (0.1 um to 1 m); throws core::InputError naming --dp otherwise.
void check_particle_diameter(double d);

// The particle sizes of --dp or --dp-file (exactly one) and --coarse-grain, checked; fills the
// request's diameters, distribution, coarse_grain and particle_diameter (K d_max).
void read_particle_sizes(const RawAdviceArgs& raw, AdviceRequest& request);

}  // namespace cfddem::advise
