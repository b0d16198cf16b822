// The window an extension may take (solver/simulation/extension_window.hpp), at the round-off a long
// run's end really carries.
#include <catch2/catch.hpp>

#include "solver/simulation/extension_window.hpp"

using cfddem::simulation::extension_window_fits;

TEST_CASE("an extension's window may grow past a run end that carries round-off", "[simulation][extend]") {
  // Campaign 1's exact run at S_c/d_p 2.38 after its first extension: window 1-3 s, its end the sum of
  // 30,000 steps of 1e-4 s. The second extension (to 4 s) was refused under an absolute 1e-12 slack.
  const double end = 3.0000000000019065;
  CHECK(extension_window_fits({1.0, 3.0}, {1.0, 4.0}, end, 1e-4));
  // A run's end up to half a fluid step past its window's end still fits; a whole step does not: those
  // rows were not kept.
  CHECK(extension_window_fits({1.0, 3.0}, {1.0, 4.0}, 3.0 + 0.49e-4, 1e-4));
  CHECK_FALSE(extension_window_fits({1.0, 3.0}, {1.0, 4.0}, 3.0 + 1e-4, 1e-4));
  CHECK_FALSE(extension_window_fits({5.0, 10.0}, {1.0, 12.0}, 10.0, 1e-4));  // starts before the kept rows
  CHECK(extension_window_fits({5.0, 10.0}, {6.0, 12.0}, 10.0, 1e-4));
  // A window that ended before the run did left rows out: they cannot come back.
  CHECK_FALSE(extension_window_fits({5.0, 8.0}, {5.0, 12.0}, 10.0, 1e-4));
  CHECK(extension_window_fits({5.0, 8.0}, {5.0, 7.5}, 10.0, 1e-4));  // inside the kept rows
}
