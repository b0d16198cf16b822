#pragma once
// Lengths and cell counts as users type them on a command line: "1.545mm",
// "90x8x500mm", "36x3x200". SI (metres) inside; a bare number is metres.
#include <array>
#include <string_view>

namespace cfddem::core {

using Length3 = std::array<double, 3>;
using Count3 = std::array<int, 3>;

// A positive, finite length with an optional unit suffix m, cm, mm, um (or µm).
double parse_length(std::string_view text, std::string_view field);

// "AxBxC": three positive lengths; a unit written only on the last one applies to all.
Length3 parse_length_triple(std::string_view text, std::string_view field);

// "NXxNYxNZ": three positive whole cell counts (at most kMaxCellsPerAxis each).
Count3 parse_count_triple(std::string_view text, std::string_view field);

inline constexpr int kMaxCellsPerAxis = 1'000'000;
inline constexpr double kMaxCellsInAll = 1e7;  // one run's grid: beyond, the gas fields alone exceed memory

}  // namespace cfddem::core
