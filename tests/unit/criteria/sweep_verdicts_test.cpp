// The verdicts a refining sweep runs by (reports/criteria/sweep_verdicts.hpp) are the report's.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "reports/criteria/pcm_verdict.hpp"
#include "reports/criteria/resolution_verdict.hpp"
#include "reports/criteria/sweep_verdicts.hpp"
#include "studies/campaign/campaign_spec.hpp"

using namespace cfddem;

namespace {

results::RunMetrics grid(std::string method, std::array<int, 3> cells, double ratio, double dr, double sd, double sd_half) {
  results::RunMetrics m;
  m.id = method + std::to_string(cells[0]);
  m.method = std::move(method);
  m.cells = cells;
  m.cell_to_particle = ratio;
  m.domain_to_cell = dr;
  m.inlet_velocity = 0.9;
  m.pressure_45mm_sd = sd;
  m.pressure_45mm_sd_half_width = sd_half;
  m.local_pressure_max = 700;
  m.psi_m_max = 1e-6;
  return m;
}

}  // namespace

TEST_CASE("every study a profile may refine has sweep verdicts, and no other", "[criteria]") {
  const std::vector<results::RunMetrics> runs{grid("exact", {25, 2, 141}, 2.4, 19.2, 100, 5)};
  for (const auto& [study, kind] : campaign::kRefinableStudies) CHECK_NOTHROW(criteria::sweep_points(study, runs));
  for (const auto& study : campaign::kStudyKinds) {
    if (campaign::kRefinableStudies.count(study)) continue;
    CHECK_THROWS_AS(criteria::sweep_points(study, runs), std::invalid_argument);
  }
}

TEST_CASE("PCM sweep points carry pcm_points' verdicts at S_c/d_p", "[criteria]") {
  auto pcm_bad = grid("pcm", {25, 2, 141}, 2.4, 19.2, 100, 5);
  pcm_bad.psi_m_max = 0.2;  // far past kPsiAcceptable
  const std::vector<results::RunMetrics> runs{grid("exact", {25, 2, 141}, 2.4, 19.2, 100, 5), pcm_bad,
                                              grid("pcm", {13, 1, 74}, 4.66, 9.9, 100, 5),
                                              grid("exact", {13, 1, 74}, 4.66, 9.9, 100, 5)};
  const auto sweep = criteria::sweep_points("pcm_critical", runs);
  const auto points = criteria::pcm_points(runs);
  REQUIRE(sweep.size() == points.size());
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    CHECK(sweep[i].ratio == points[i].cell_to_particle);
    CHECK(sweep[i].verdict == points[i].verdict);
  }
  const auto found = analysis::critical_ratio(sweep);
  CHECK(found.found);
  CHECK(found.last_failing == 2.4);
  CHECK(found.first_passing == 4.66);
}

TEST_CASE("domain resolution is judged at S_d/S_c against the finest grid by SD intervals", "[criteria]") {
  // Finest SD 100 +- 2; 85 +- 2 is a ratio 0.85 +- ~0.03 (inside 1 +- 0.25): pass; 60 +- 2 fails;
  // 77 +- 6 straddles 0.75: undecided.
  const std::vector<results::RunMetrics> runs{
      grid("exact", {52, 4, 280}, 1.2, 26.2, 100, 2), grid("exact", {26, 2, 140}, 2.4, 19.3, 85, 2),
      grid("exact", {17, 1, 98}, 3.9, 12.2, 77, 6), grid("exact", {10, 1, 55}, 6.2, 6.2, 60, 2)};
  const auto sweep = criteria::sweep_points("domain_resolution", runs);
  REQUIRE(sweep.size() == 4);
  CHECK(sweep[0].ratio == 26.2);
  CHECK(sweep[0].verdict == analysis::Verdict::pass);
  CHECK(sweep[1].verdict == analysis::Verdict::pass);
  CHECK(sweep[2].verdict == analysis::Verdict::undecided);
  CHECK(sweep[3].verdict == analysis::Verdict::fail);
  const auto found = analysis::critical_ratio(sweep);
  CHECK(found.last_failing == 6.2);
  CHECK(found.first_passing == 19.3);
  CHECK(found.undecided == std::vector<double>{12.2});
  const auto alone = criteria::sweep_points("lower_limit", runs);
  CHECK(alone[3].verdict == analysis::Verdict::pass);
  CHECK(alone[2].verdict == analysis::Verdict::undecided);
  CHECK(alone[1].verdict == analysis::Verdict::fail);
  CHECK(alone[0].verdict == analysis::Verdict::fail);
}

TEST_CASE("a frequency is judged at the centre of its own interval, the segments' mean peak", "[criteria][frequency]") {
  // SDs alike (100 +- 2 each): the frequency decides. The finest grid's segments read 3.0 +- 0.1 Hz,
  // its whole-window Welch peak 2.5; the coarse grid's segments 2.9 +- 0.1, its Welch peak 3.4. On the
  // segments: difference -0.1 +- 0.14 inside +-0.75 (25 % of 3.0), a pass. Centred on the Welch
  // peaks with the segments' half-widths, the difference would be +0.9: a fail the intervals do not say.
  auto fine = grid("exact", {33, 3, 183}, 1.75, 26.3, 100, 2);
  auto coarse = grid("exact", {7, 1, 36}, 7.3, 6.3, 100, 2);
  fine.pressure_frequency = {2.5, 0.25};
  fine.pressure_frequency_estimate = 3.0;
  fine.pressure_frequency_half_width = 0.1;
  coarse.pressure_frequency = {3.4, 0.25};
  coarse.pressure_frequency_estimate = 2.9;
  coarse.pressure_frequency_half_width = 0.1;
  CHECK(fine.frequency_centre() == 3.0);
  const auto sweep = criteria::sweep_points("domain_resolution", {fine, coarse});
  REQUIRE(sweep.size() == 2);
  CHECK(sweep[1].verdict == analysis::Verdict::pass);
  const auto reference = criteria::finest_reference({&fine, &coarse});
  CHECK(reference.frequency == 3.0);
  CHECK(reference.frequency_half_width == 0.1);
  // Segments 2.0 +- 0.1 against 3.0 +- 0.1: -1.0 +- 0.14 wholly outside +-0.75, a fail.
  coarse.pressure_frequency_estimate = 2.0;
  CHECK(criteria::sweep_points("domain_resolution", {fine, coarse})[1].verdict == analysis::Verdict::fail);
  // A window too short for segments has no estimate: the Welch peak is judged, as an exact value.
  coarse.pressure_frequency_estimate = coarse.pressure_frequency_half_width = std::nan("");
  coarse.pressure_frequency = {2.9, 0.25};
  CHECK(coarse.frequency_centre() == 2.9);
  CHECK(criteria::sweep_points("domain_resolution", {fine, coarse})[1].verdict == analysis::Verdict::pass);
}

TEST_CASE("a sweep whose planned reference grid has not finished cannot be judged yet", "[criteria][reference]") {
  const auto planned = [](const std::string& id, double ratio, double dr, const std::string& state) {
    results::RunResult r;
    r.id = id;
    r.state = state;
    r.parameters = {{"dr", {{"cell_to_particle", ratio}, {"domain_to_cell", dr}, {"cells", {5, 1, 26}}}}};
    return r;
  };
  results::ProfileResults p;
  p.runs = {planned("fine", 1.75, 26.3, "pending"), planned("mid", 7.3, 6.3, "done"), planned("coarse", 9.1, 5.07, "done")};
  // Domain resolution judges by the finest planned grid, still pending; the lower limit by the
  // coarsest, finished.
  const auto waiting = criteria::reference_not_finished(p, true);
  REQUIRE(waiting);
  CHECK(waiting->find("S_d/S_c 26.3") != std::string::npos);
  CHECK(waiting->find("`fine`") != std::string::npos);
  CHECK_FALSE(criteria::reference_not_finished(p, false));
  p.runs[0].state = "done";
  CHECK_FALSE(criteria::reference_not_finished(p, true));
  p.runs[2].state = "failed";
  CHECK(criteria::reference_not_finished(p, false));
  // A plan without grid ratios (grids by scene patches) has no planned reference to wait for.
  for (auto& r : p.runs) r.parameters = {{"method", "exact"}};
  CHECK_FALSE(criteria::reference_not_finished(p, false));
}
