#pragma once
// Loads and validates the literature cases (data/table4_cases.csv, see README.md there).
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "literature/study_case.hpp"

namespace cfddem::literature {

// A row whose printed S_d/d_p differs from (S_d/S_c)(S_c/d_p) by more than the
// tolerance. Reported with both values and kept as printed, never silently fixed.
struct IdentityViolation {
  int line;
  int number;
  std::string author;
  double printed;    // S_d/d_p as printed
  double product;    // (S_d/S_c)(S_c/d_p)
  double deviation;  // product / printed - 1
};

struct LiteratureTable {
  std::string source;
  std::vector<StudyCase> cases;
  std::vector<IdentityViolation> identity_violations;
};

inline constexpr double kIdentityTolerance = 0.01;  // 1 %: the rows print 2-4 significant digits
// Beyond 25 % a row contradicts itself (a misplaced decimal point, swapped columns): refused.
inline constexpr double kIdentityLimit = 0.25;

// The header the data file must start with, comma separated.
std::string_view table4_header();

// Parses and validates every row. A malformed row (or one breaking the identity by more than
// kIdentityLimit) throws core::InputError whose field is
// "<source>:<line>: <column>", naming the value and the rule.
LiteratureTable load_table4(std::string_view csv_text, std::string_view source);
LiteratureTable load_table4_file(const std::filesystem::path& path);

// The curated Table 4 compiled into the program.
std::string_view embedded_table4();
inline constexpr std::string_view kEmbeddedTable4Name = "literature/data/table4_cases.csv";

}  // namespace cfddem::literature
