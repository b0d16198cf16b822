// pressure_traces_script: each run's trace is the last 3 s of its own window, about the whole
// window's mean, offset 400 Pa below the one above it.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "reports/findings/pressure_traces.hpp"

using namespace cfddem;

namespace {

// A series sampled every 0.01 s over [begin, end] (times exact in centiseconds): `low` before
// `step_at`, `high` from there on.
signal::TimeSeries step(int begin_cs, int end_cs, int step_cs, double low, double high) {
  signal::TimeSeries s;
  for (int k = begin_cs; k <= end_cs; ++k) {
    s.time.push_back(k / 100.0);
    s.values.push_back(k < step_cs ? low : high);
  }
  return s;
}

// The rows of datablock `name` in a gnuplot script.
std::vector<std::vector<double>> rows_of(const std::string& script, const std::string& name) {
  std::istringstream in(script.substr(script.find("$" + name + " << EOD")));
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line) && line != "EOD") {
    std::istringstream cells(line);
    double t = 0, p = 0;
    cells >> t >> p;
    rows.push_back({t, p});
  }
  return rows;
}

}  // namespace

TEST_CASE("a run's trace is the last 3 s of its window, about the window's mean", "[findings][traces]") {
  // 1-11 s: 0 Pa to 8 s, 10 Pa after; the window's mean is (700 x 0 + 301 x 10) / 1001 samples.
  const auto long_run = step(100, 1100, 800, 0.0, 10.0);
  const double mean = 3010.0 / 1001.0;
  // 1-3 s, shorter than the span: drawn whole, about its own mean of 5 Pa (half the samples each).
  const auto short_run = step(100, 299, 200, 0.0, 10.0);
  const auto script =
      findings::pressure_traces_script({{"S_d/S_c = 26.3", long_run}, {"S_d/S_c = 6.32", short_run}}, std::nullopt);
  const auto first = rows_of(script, "run0"), second = rows_of(script, "run1");
  REQUIRE(first.size() == 301);  // 8.00 to 11.00 s
  CHECK(first.front()[0] == Approx(0.0).margin(1e-12));
  CHECK(first.back()[0] == Approx(3.0).margin(1e-9));
  for (const auto& row : first) CHECK(row[1] == Approx(10.0 - mean).margin(1e-6));
  REQUIRE(second.size() == 200);
  CHECK(second.back()[0] == Approx(1.99).margin(1e-9));
  CHECK(second.front()[1] == Approx(0.0 - 5.0 - findings::kTraceOffset).margin(1e-6));
  CHECK(second.back()[1] == Approx(10.0 - 5.0 - findings::kTraceOffset).margin(1e-6));
  CHECK(script.find("title 'S_d/S_c = 6.32'") != std::string::npos);
}

TEST_CASE("the experiment's trace goes on top, the runs 400 Pa apart below it", "[findings][traces]") {
  const auto experiment = step(0, 300, 150, -50.0, 50.0);
  const auto run = step(100, 400, 250, 0.0, 0.0);
  const auto script = findings::pressure_traces_script({{"S_c/d_p = 1.38", run}}, experiment);
  const auto top = rows_of(script, "experiment"), below = rows_of(script, "run0");
  CHECK(top.front()[1] == Approx(-50.0));
  CHECK(top.back()[1] == Approx(50.0));
  for (const auto& row : below) CHECK(row[1] == Approx(-findings::kTraceOffset));
  CHECK(script.find("$experiment using 1:2") < script.find("$run0 using 1:2"));
}
