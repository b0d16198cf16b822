#include "studies/casemesh/mfix_grid.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::casemesh {

namespace {

using core::InputError;

std::string key(const char* stem, char axis) { return fmt::format(stem, axis); }

// Relative agreement of lengths given twice (MFiX compares them exactly; a file written with
// fewer digits than the sum needs a little slack).
bool agrees(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); }

struct Segment {
  double length;
  int cells;
  double expansion, first, last;  // first / last > 0: given, < 0: copy the neighbour's, 0: neither
  std::vector<double> widths;
};

std::vector<Segment> control_segments(const MfixKeywords& k, char a, double lower) {
  std::vector<Segment> out;
  double start = lower;
  for (const auto& index : k.indices(key("cp{}", a))) {
    const int n = index.at(0) + 1;  // cpx(0) ends segment 1
    const double end = *k.number(key("cp{}", a), index);
    if (!(end > start))
      throw InputError(k.where(key("cp{}", a), index), fmt::format("{}", end),
                       fmt::format("must lie beyond the segment's start {} (control points increase)", start));
    const auto cells = k.integer(key("nc{}", a), {n});
    if (!cells || *cells <= 1 || *cells > 100000)
      throw InputError(k.where(key("nc{}", a), {n}), cells ? std::to_string(*cells) : "",
                       "must be 2 to 100000 cells (MFiX requires at least 2 for a segment)");
    Segment s{end - start, *cells, k.number(key("er{}", a), {n}).value_or(1.0),
              k.number(key("first_d{}", a), {n}).value_or(0.0), k.number(key("last_d{}", a), {n}).value_or(0.0), {}};
    if (!(s.expansion > 0))
      throw InputError(k.where(key("er{}", a), {n}), fmt::format("{}", s.expansion), "must be > 0 (last / first width)");
    if (s.first != 0 && s.last != 0)
      throw InputError(k.where(key("first_d{}", a), {n}), fmt::format("{}", s.first),
                       fmt::format("and {} = {} cannot both be given", key("last_d{}", a), s.last));
    for (const double edge : {s.first, s.last})
      if (edge >= s.length)
        throw InputError(k.where(key(edge == s.first ? "first_d{}" : "last_d{}", a), {n}), fmt::format("{}", edge),
                         fmt::format("must be smaller than its segment ({} m)", s.length));
    out.push_back(s);
    start = end;
  }
  return out;
}

// Widths of segments given by a ratio or by one end's width, then of those that copy a neighbour's.
void fill_segments(std::vector<Segment>& segs) {
  const auto by_first = [](Segment& s, double first) {
    const double r = ratio_for_first_width(s.length, s.cells, first);
    s.widths = segment_widths(s.length, s.cells, std::pow(r, s.cells - 1));
  };
  const auto by_last = [](Segment& s, double last) {
    const double r = 1.0 / ratio_for_first_width(s.length, s.cells, last);
    s.widths = segment_widths(s.length, s.cells, std::pow(r, s.cells - 1));
  };
  for (auto& s : segs) {
    if (s.first > 0) by_first(s, s.first);
    else if (s.last > 0) by_last(s, s.last);
    else if (s.first == 0 && s.last == 0) s.widths = segment_widths(s.length, s.cells, s.expansion);
  }
  for (std::size_t n = 0; n < segs.size(); ++n)
    if (segs[n].first < 0 && n > 0 && !segs[n - 1].widths.empty()) by_first(segs[n], segs[n - 1].widths.back());
  for (std::size_t n = segs.size(); n-- > 0;)
    if (segs[n].last < 0 && n + 1 < segs.size() && !segs[n + 1].widths.empty()) by_last(segs[n], segs[n + 1].widths.front());
  for (auto& s : segs)  // a copy with nothing to copy from: MFiX falls back to the expansion ratio
    if (s.widths.empty()) s.widths = segment_widths(s.length, s.cells, s.expansion);
}

}  // namespace

double MfixAxis::upper() const { return std::accumulate(widths.begin(), widths.end(), lower); }

std::vector<double> segment_widths(double length, int cells, double expansion) {
  if (cells == 1 || expansion == 1.0) return std::vector<double>(static_cast<std::size_t>(cells), length / cells);
  const double r = std::pow(expansion, 1.0 / (cells - 1));
  std::vector<double> w{length * (1 - r) / (1 - std::pow(r, cells))};
  for (int i = 1; i < cells; ++i) w.push_back(w.back() * r);
  return w;
}

double ratio_for_first_width(double length, int cells, double first) {
  // The series' total first (r^n - 1) / (r - 1) = first expm1(n x) / expm1(x), x = log r, grows
  // with x (and is exact near r = 1 in this form): bisect x.
  const auto total = [&](double x) { return x == 0.0 ? first * cells : first * std::expm1(cells * x) / std::expm1(x); };
  double lo = std::log(1e-6), hi = std::log(1e6);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(mid) < length ? lo : hi) = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

namespace {

// The widths dx(0), dx(1), ... as given, without a gap.
std::vector<double> listed_widths(const MfixKeywords& k, char a) {
  std::vector<double> w;
  const auto given = k.indices(key("d{}", a));
  for (std::size_t i = 0; i < given.size(); ++i) {
    const double v = *k.number(key("d{}", a), given[i]);
    if (given[i] != MfixKeywords::Index{static_cast<int>(i)} || !(v > 0))
      throw InputError(k.where(key("d{}", a), given[i]), fmt::format("{}", v),
                       fmt::format("must be a width > 0, the widths given for {0}(0), {0}(1), ... without a gap",
                                   key("d{}", a)));
    w.push_back(v);
  }
  return w;
}

// A 2-D project's one cell in z (MFiX check_geometry_prereqs.f): dz(1), else zlength, else
// z_max - z_min, else 1 m.
MfixAxis flat_axis(const MfixKeywords& k, std::optional<int> count, std::optional<double> upper, double lower) {
  if (count && *count != 1)
    throw InputError(k.where("kmax"), std::to_string(*count), "must be 1 (or absent) when no_k = .True.");
  MfixAxis z{'z', lower, {}};
  if (const auto dz = k.number("dz", {1})) z.widths = {*dz};
  else z.widths = {upper ? *upper - lower : 1.0};
  if (!(z.widths[0] > 0)) throw InputError(k.where(k.has("dz") ? "dz" : "z_max", {}), fmt::format("{}", z.widths[0]), "must give a depth > 0");
  return z;
}

// MFiX's rules for an axis given by any two of its length, count and widths (check_axis.f): one
// width repeats over the count; a count follows from the length and one width; the widths' sum
// may differ from the length by at most 1 %.
// `length` is NaN when not given.
std::vector<double> counted_widths(const MfixKeywords& k, char a, std::optional<int> count, double length,
                                   const char* count_key, const std::string& length_key) {
  auto w = listed_widths(k, a);
  const bool has_length = !std::isnan(length);
  if ((count ? 1 : 0) + (has_length ? 1 : 0) + (w.empty() ? 0 : 1) < 2)
    throw InputError(fmt::format("{} {}", k.source(), w.empty() ? length_key : count_key), "",
                     fmt::format("is required: MFiX needs two of {}, {} and {}", length_key, count_key, key("d{}", a)));
  if (has_length && !(length > 0))
    throw InputError(k.where(length_key), fmt::format("{}", length), "must give a length > 0");
  if (!count) count = w.size() == 1 ? static_cast<int>(std::lround(length / w[0])) : static_cast<int>(w.size());
  if (*count < 1 || *count > 100000) throw InputError(k.where(count_key), std::to_string(*count), "must be 1 to 100000 cells");
  const auto n = static_cast<std::size_t>(*count);
  if (w.empty()) w.assign(n, length / *count);
  if (w.size() == 1) w.assign(n, w[0]);
  if (w.size() != n)
    throw InputError(k.where(count_key), std::to_string(n),
                     fmt::format("disagrees with the {} widths {}(0).. given", w.size(), key("d{}", a)));
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  if (has_length && std::abs(sum - length) > 0.01 * length)
    throw InputError(k.where(length_key), fmt::format("{}", length),
                     fmt::format("disagrees with the sum of the widths, {} m, by more than MFiX's 1 %", sum));
  return w;
}

}  // namespace

MfixAxis mfix_axis(const MfixKeywords& k, char a) {
  MfixAxis axis{a, k.number(key("{}_min", a)).value_or(0.0), {}};
  std::string upper_key = key("{}_max", a);  // or the legacy length from 0
  std::optional<double> upper = k.number(upper_key);
  if (!upper)
    if (const auto length = k.number(key("{}length", a))) upper = axis.lower + *length, upper_key = key("{}length", a);
  const char* count_key = a == 'x' ? "imax" : a == 'y' ? "jmax" : "kmax";
  const std::optional<int> count = k.integer(count_key);
  if (a == 'z' && k.logical("no_k").value_or(false)) return flat_axis(k, count, upper, axis.lower);
  if (!k.indices(key("cp{}", a)).empty()) {
    auto segs = control_segments(k, a, axis.lower);
    fill_segments(segs);
    for (const auto& s : segs) axis.widths.insert(axis.widths.end(), s.widths.begin(), s.widths.end());
    if (count && static_cast<std::size_t>(*count) != axis.widths.size())
      throw InputError(k.where(count_key), std::to_string(*count),
                       fmt::format("disagrees with the {} cells of the control points' segments", axis.widths.size()));
    if (upper && !agrees(*upper, axis.upper()))
      throw InputError(k.where(upper_key), fmt::format("{}", *upper),
                       fmt::format("disagrees with the last control point, {} m", axis.upper()));
    return axis;
  }
  const double length = upper ? *upper - axis.lower : std::numeric_limits<double>::quiet_NaN();
  axis.widths = counted_widths(k, a, count, length, count_key, upper_key);
  return axis;
}

}  // namespace cfddem::casemesh
