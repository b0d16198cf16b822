#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "solver/core/input_error.hpp"
#include "studies/signal/time_series.hpp"

using namespace cfddem::signal;
using Catch::Matchers::Contains;

TEST_CASE("windowing keeps the closed interval", "[signal][series]") {
  const TimeSeries s{{0, 1, 2, 3, 4, 5}, {0, 10, 20, 30, 40, 50}};
  const auto w = window(s, 1, 4);
  CHECK(w.time == std::vector<double>{1, 2, 3, 4});
  CHECK(w.values == std::vector<double>{10, 20, 30, 40});
}

TEST_CASE("resampling is exact for a piecewise-linear trace", "[signal][series]") {
  // Uneven samples of v = 3 t - 1 (digitised traces look like this).
  const TimeSeries s{{0.0, 0.013, 0.05, 0.051, 0.2, 0.31}, {-1.0, -0.961, -0.85, -0.847, -0.4, -0.07}};
  REQUIRE_FALSE(is_uniform(s));
  const auto r = resample_uniform(s, 0.01);
  CHECK(is_uniform(r));
  CHECK(r.size() == 32);
  for (std::size_t i = 0; i < r.size(); ++i) CHECK(r.values[i] == Approx(3 * r.time[i] - 1).margin(1e-12));
}

TEST_CASE("bad series name the sample and the rule", "[signal][series][bad-input]") {
  CHECK_THROWS_WITH(validate({{0, 1, 1}, {0, 0, 0}}, "p45"), Contains("p45[2].t") && Contains("later"));
  CHECK_THROWS_WITH(validate({{0, 1}, {0, NAN}}, "p45"), Contains("p45[1]") && Contains("finite"));
  CHECK_THROWS_WITH(validate({{0}, {0}}, "p45"), Contains("two samples"));
  CHECK_THROWS_WITH(validate({{0, 1}, {0}}, "p45"), Contains("one value per time"));
}

TEST_CASE("CSV columns are read by name", "[signal][series]") {
  const auto path = std::filesystem::temp_directory_path() / ("cfddem-series-test-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(path) << "t,p,eps\n0.0,480,0.5\n0.1,520,0.55\n0.2,500,0.52\n";
  const auto s = read_csv_columns(path, "t", "eps");
  CHECK(s.values == std::vector<double>{0.5, 0.55, 0.52});
  CHECK_THROWS_WITH(read_csv_columns(path, "t", "voidage"), Contains("has no column 'voidage'"));
  std::ofstream(path) << "t,p\n0.0,480\n0.1,x\n";
  CHECK_THROWS_WITH(read_csv_columns(path, "t", "p"), Contains(":3") && Contains("'x' must be a number"));
  std::filesystem::remove(path);
}
