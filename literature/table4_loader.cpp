#include "literature/table4_loader.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/utf8.hpp"

namespace cfddem::literature {

namespace {

using core::InputError;

constexpr std::string_view kHeader =
    "case,author,ref,dimension,system,d_p_mm,Sd_over_dp,Sd_over_Sc,Sc_over_dp,method,note";
constexpr std::size_t kColumns = 11;
const char* const kColumnNames[kColumns] = {"case",       "author",     "ref",        "dimension",
                                            "system",     "d_p_mm",     "Sd_over_dp", "Sd_over_Sc",
                                            "Sc_over_dp", "method",     "note"};

class Row {
 public:
  Row(std::vector<std::string> fields, std::string where) : fields_(std::move(fields)), where_(std::move(where)) {}

  const std::string& text(std::size_t column) const {
    const std::string& v = fields_[column];
    if (v.empty()) fail(column, v, "is required and empty");
    if (!core::is_utf8(v)) fail(column, v, "must be UTF-8 text");
    return v;
  }

  double positive(std::size_t column) const {
    const std::string& v = text(column);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (ec != std::errc() || ptr != v.data() + v.size() || !std::isfinite(value)) {
      fail(column, v, "must be a number");
    }
    if (!(value > 0.0)) fail(column, v, "must be positive");
    return value;
  }

  int whole(std::size_t column) const {
    const std::string& v = text(column);
    int value = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
    if (ec != std::errc() || ptr != v.data() + v.size() || value < 1) {
      fail(column, v, "must be a whole number >= 1");
    }
    return value;
  }

  template <class Enum, std::size_t N>
  Enum choice(std::size_t column, const std::pair<std::string_view, Enum> (&options)[N]) const {
    const std::string& v = text(column);
    std::string names;
    for (const auto& [name, value] : options) {
      if (v == name) return value;
      names += (names.empty() ? "" : ", ") + std::string(name);
    }
    fail(column, v, "must be one of " + names);
  }

  [[noreturn]] void fail(std::size_t column, std::string_view value, std::string rule) const {
    throw InputError(fmt::format("{}: {}", where_, kColumnNames[column]), value, std::move(rule));
  }

 private:
  std::vector<std::string> fields_;
  std::string where_;
};

constexpr std::pair<std::string_view, Dimension> kDimensions[] = {
    {"2D", Dimension::two_d}, {"Pseudo2D", Dimension::pseudo_two_d}, {"3D", Dimension::three_d}};
constexpr std::pair<std::string_view, FluidSystem> kSystems[] = {{"G-S", FluidSystem::gas_solid},
                                                                   {"L-S", FluidSystem::liquid_solid}};
constexpr std::pair<std::string_view, VoidFractionMethod> kMethods[] = {
    {"PCM", VoidFractionMethod::pcm}, {"Analytical", VoidFractionMethod::analytical},
    {"NS", VoidFractionMethod::not_specified}};

StudyCase parse_row(const Row& row, int line) {
  StudyCase c{};
  c.line = line;
  c.number = row.whole(0);
  c.author = row.text(1);
  c.reference = row.whole(2);
  c.dimension = row.choice(3, kDimensions);
  c.system = row.choice(4, kSystems);
  c.particle_diameter = row.positive(5) * 1e-3;
  c.domain_to_particle = row.positive(6);
  c.domain_to_cell = row.positive(7);
  c.cell_to_particle = row.positive(8);
  c.method = row.choice(9, kMethods);
  c.note = row.text(10);
  return c;
}

}  // namespace

std::string_view table4_header() { return kHeader; }

LiteratureTable load_table4(std::string_view csv_text, std::string_view source) {
  LiteratureTable table{std::string(source), {}, {}};
  std::istringstream in{std::string(csv_text)};
  std::string line;
  std::set<int> numbers;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string where = fmt::format("{}:{}", source, line_no);
    if (line_no == 1) {
      if (line != kHeader) throw InputError(where, line, fmt::format("must be the header '{}'", kHeader));
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    auto fields = core::split_csv_record(line, where);
    if (fields.size() != kColumns) {
      throw InputError(where, line, fmt::format("has {} fields; a row needs {} ({})", fields.size(), kColumns, kHeader));
    }
    StudyCase c = parse_row(Row(std::move(fields), where), line_no);
    if (!numbers.insert(c.number).second) {
      throw InputError(where + ": case", std::to_string(c.number), "repeats an earlier case number");
    }
    const double product = c.domain_to_cell * c.cell_to_particle;
    if (std::abs(c.identity_deviation()) > kIdentityLimit) {
      throw InputError(where + ": Sd_over_dp", fmt::format("{:g}", c.domain_to_particle),
                       fmt::format("disagrees with (Sd_over_Sc)(Sc_over_dp) = {:.5g} by {:+.0f} % (at most {:.0f} %: "
                                   "a row must agree with itself)",
                                   product, 100 * c.identity_deviation(), 100 * kIdentityLimit));
    }
    if (std::abs(c.identity_deviation()) > kIdentityTolerance) {
      table.identity_violations.push_back({line_no, c.number, c.author, c.domain_to_particle,
                                           product, c.identity_deviation()});
    }
    table.cases.push_back(std::move(c));
  }
  if (line_no == 0) throw InputError(std::string(source), "", "is empty; it needs the header and one row per case");
  if (table.cases.empty()) throw InputError(std::string(source), "", "has a header but no cases");
  return table;
}

LiteratureTable load_table4_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError("--data", path.string(), "cannot be opened for reading");
  std::ostringstream text;
  text << file.rdbuf();
  return load_table4(text.str(), path.string());
}

}  // namespace cfddem::literature
