#include "studies/signal/time_series.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"

namespace cfddem::signal {

using core::InputError;

void validate(const TimeSeries& s, std::string_view name) {
  if (s.time.size() != s.values.size()) {
    throw InputError(std::string(name), fmt::format("{} times, {} values", s.time.size(), s.values.size()),
                     "must have one value per time");
  }
  if (s.size() < 2) throw InputError(std::string(name), std::to_string(s.size()), "needs at least two samples");
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s.time[i]) || !std::isfinite(s.values[i])) {
      throw InputError(fmt::format("{}[{}]", name, i), fmt::format("{}, {}", s.time[i], s.values[i]), "must be finite");
    }
    if (i > 0 && !(s.time[i] > s.time[i - 1])) {
      throw InputError(fmt::format("{}[{}].t", name, i), fmt::format("{}", s.time[i]),
                       fmt::format("must be later than the sample before ({})", s.time[i - 1]));
    }
  }
}

TimeSeries window(const TimeSeries& s, double begin, double end) {
  TimeSeries out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time[i] >= begin && s.time[i] <= end) {
      out.time.push_back(s.time[i]);
      out.values.push_back(s.values[i]);
    }
  }
  return out;
}

bool is_uniform(const TimeSeries& s, double tolerance) {
  if (s.size() < 3) return true;
  const double mean_step = s.duration() / static_cast<double>(s.size() - 1);
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (std::abs(s.time[i] - s.time[i - 1] - mean_step) > tolerance * mean_step) return false;
  }
  return true;
}

TimeSeries resample_uniform(const TimeSeries& s, double dt) {
  if (!(dt > 0.0) || s.size() < 2) throw std::invalid_argument("resample_uniform: needs dt > 0 and two samples");
  TimeSeries out;
  const auto n = static_cast<std::size_t>(std::floor(s.duration() / dt * (1.0 + 1e-12))) + 1;
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = s.time.front() + static_cast<double>(i) * dt;
    while (k + 2 < s.size() && s.time[k + 1] < t) ++k;
    const double w = (t - s.time[k]) / (s.time[k + 1] - s.time[k]);
    out.time.push_back(t);
    out.values.push_back((1.0 - w) * s.values[k] + w * s.values[k + 1]);
  }
  return out;
}

TimeSeries read_csv_columns(const std::filesystem::path& path, std::string_view time_column,
                            std::string_view value_column) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot be opened for reading");
  std::string line;
  std::getline(in, line);
  const auto header = core::split_csv_record(line, path.string() + ":1");
  const auto column = [&](std::string_view name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path.string() + ":1", line, fmt::format("has no column '{}'", name));
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t ct = column(time_column), cv = column(value_column);
  TimeSeries s;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}", path.string(), line_no);
    const auto fields = core::split_csv_record(line, where);
    const auto number = [&](std::size_t c) {
      if (c >= fields.size()) throw InputError(where, line, fmt::format("has no column {}", c + 1));
      double v = 0.0;
      const auto& f = fields[c];
      const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || ptr != f.data() + f.size()) throw InputError(where, f, "must be a number");
      return v;
    };
    s.time.push_back(number(ct));
    s.values.push_back(number(cv));
  }
  validate(s, path.string());
  return s;
}

}  // namespace cfddem::signal
