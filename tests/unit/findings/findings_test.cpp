#include <catch2/catch.hpp>

#include <cmath>

#include "reports/findings/campaign_findings.hpp"
#include "reports/findings/pcm_findings.hpp"
#include "studies/refmap/thresholds_file.hpp"

using namespace cfddem;
using namespace cfddem::findings;

namespace {
results::RunMetrics run(std::string method, std::array<int, 3> cells, double ratio, double peak, double psi,
                        double u = 0.9) {
  results::RunMetrics m;
  m.id = method + std::to_string(cells[0]);
  m.method = std::move(method);
  m.cells = cells;
  m.cell_to_particle = ratio;
  m.local_pressure_max = peak;
  m.psi_m_max = psi;
  m.inlet_velocity = u;
  return m;
}
}  // namespace

TEST_CASE("PCM runs pair with the exact run of their grid and velocity", "[findings][pcm]") {
  const std::vector<results::RunMetrics> runs{
      run("exact", {25, 2, 141}, 2.4, 700, 1e-6), run("pcm", {25, 2, 141}, 2.4, 2100, 0.25),
      run("pcm", {13, 1, 74}, 4.66, 720, 2e-5), run("exact", {13, 1, 74}, 4.66, 700, 1e-6),
      run("pcm", {13, 1, 74}, 4.66, 900, 0.002, 2.3),  // no exact partner at 2.3 m/s
      run("pcm", {16, 2, 87}, 3.27, 1000, 0.005), run("exact", {16, 2, 87}, 3.27, 700, 1e-6)};
  const auto points = pcm_points(runs);
  REQUIRE(points.size() == 4);
  // Sorted by velocity, then ratio.
  CHECK(points[0].cell_to_particle == 2.4);
  CHECK(points[0].chi == Approx(3.0));
  CHECK_FALSE(points[0].acceptable);            // psi_m 25 %
  CHECK(points[1].chi == Approx(1000.0 / 700));  // psi fine, chi 1.43 too far from 1
  CHECK_FALSE(points[1].acceptable);
  CHECK(points[2].chi == Approx(720.0 / 700));
  CHECK(points[2].acceptable);
  CHECK(points[2].psi_exact == 1e-6);
  CHECK(std::isnan(points[3].chi));  // judged on psi_m alone
  CHECK(points[3].acceptable);
  CHECK(points[3].inlet_velocity == 2.3);
}

TEST_CASE("a PCM sweep without exact runs is judged, and said to be judged, on psi_m alone", "[findings][pcm]") {
  const std::vector<results::RunMetrics> alone{run("pcm", {25, 2, 141}, 2.4, 2100, 0.0306, 2.3),
                                               run("pcm", {13, 1, 74}, 4.66, 720, 2e-5, 2.3)};
  const auto points = pcm_points(alone);
  REQUIRE(points.size() == 2);
  CHECK_FALSE(points[0].acceptable);  // 3.06 % over the 1 % line
  CHECK(points[1].acceptable);
  CHECK(pcm_rule(points).find("psi_m,max alone") != std::string::npos);
  CHECK(pcm_rule(points).find("chi - 1") == std::string::npos);
  auto paired = alone;
  paired.push_back(run("exact", {13, 1, 74}, 4.66, 700, 1e-6, 2.3));
  CHECK(pcm_rule(pcm_points(paired)) == pcm_rule());
}

TEST_CASE("measured thresholds take the first campaign that bracketed a criterion", "[findings]") {
  analysis::CriticalRatio a;
  a.found = true, a.value = 3.96, a.uncertainty = 0.7;
  analysis::CriticalRatio b = a;
  b.value = 4.5;
  analysis::CriticalRatio none;
  none.note = "every ratio swept passes";
  const std::vector<CriticalFinding> found{{Criterion::pcm, "(S_c/d_p)_PCM", a, "", "pcm_vs_exact", "quick"},
                                           {Criterion::pcm, "(S_c/d_p)_PCM at 2.3 m/s", b, "", "flow_regimes", "quick"},
                                           {Criterion::lower, "(S_c/d_p)_CFD-DEM", none, "", "lower_limit", "quick"}};
  const auto j = measured_thresholds(found);
  const auto t = refmap::thresholds_from_json(j.at("thresholds"), "test");
  CHECK(t.pcm.value == 3.96);
  CHECK(t.pcm.band == 0.7);
  CHECK(t.lower.value == refmap::kSeedThresholds.lower.value);
  CHECK(t.domain_resolution.value == refmap::kSeedThresholds.domain_resolution.value);
  CHECK(j.at("sources").at("pcm_cell_to_particle") == "campaign pcm_vs_exact (quick): (S_c/d_p)_PCM");
  CHECK(j.at("sources").at("min_cell_to_particle") == "seed");
}

TEST_CASE("chi of the 99.5 % quantiles and the interval their intervals bound it to", "[findings][pcm][quantile]") {
  auto pcm = run("pcm", {25, 2, 141}, 2.4, 2100, 0.25);
  auto exact = run("exact", {25, 2, 141}, 2.4, 700, 1e-6);
  pcm.local_pressure_quantile = 1500, pcm.local_pressure_quantile_lower = 1400, pcm.local_pressure_quantile_upper = 1650;
  exact.local_pressure_quantile = 600, exact.local_pressure_quantile_lower = 550, exact.local_pressure_quantile_upper = 700;
  const auto points = pcm_points({pcm, exact});
  REQUIRE(points.size() == 1);
  CHECK(points[0].chi == Approx(3.0));  // the seed's, of the maxima
  CHECK(points[0].chi_quantile == Approx(2.5));
  CHECK(points[0].chi_quantile_lower == Approx(2.0));  // 1400 / 700
  CHECK(points[0].chi_quantile_upper == Approx(3.0));  // 1650 / 550
  // Without quantiles (a run read before they were computed): NaN, not a ratio of zeros.
  CHECK(std::isnan(pcm_points({run("pcm", {25, 2, 141}, 2.4, 2100, 0.25), run("exact", {25, 2, 141}, 2.4, 700, 1e-6)})[0]
                       .chi_quantile));
}

TEST_CASE("a PCM grid's verdict follows its chi interval: pass inside 1 +- 0.25, fail outside, else undecided",
          "[findings][pcm][equivalence]") {
  const auto verdict_for = [](double pcm_lower, double pcm_upper, double psi) {
    auto pcm = run("pcm", {13, 1, 74}, 4.66, 2000, psi);  // maxima far apart: only the intervals decide
    auto exact = run("exact", {13, 1, 74}, 4.66, 700, 1e-6);
    pcm.local_pressure_quantile = 0.5 * (pcm_lower + pcm_upper);
    pcm.local_pressure_quantile_lower = pcm_lower, pcm.local_pressure_quantile_upper = pcm_upper;
    exact.local_pressure_quantile = 500, exact.local_pressure_quantile_lower = 500, exact.local_pressure_quantile_upper = 500;
    return pcm_points({pcm, exact})[0].verdict;
  };
  CHECK(verdict_for(450, 600, 1e-5) == analysis::Verdict::pass);       // chi in [0.9, 1.2]
  CHECK(verdict_for(580, 700, 1e-5) == analysis::Verdict::undecided);  // [1.16, 1.4] crosses 1.25
  CHECK(verdict_for(650, 700, 1e-5) == analysis::Verdict::fail);       // [1.3, 1.4]
  CHECK(verdict_for(450, 600, 0.05) == analysis::Verdict::fail);       // psi_m,max 5 % fails whatever chi says
  CHECK_FALSE(pcm_points({run("pcm", {13, 1, 74}, 4.66, 2000, 1e-5), run("exact", {13, 1, 74}, 4.66, 700, 1e-6)})[0].acceptable);
}

TEST_CASE("figures and labels of profiles named alike in two campaign folders carry the folder's name", "[findings]") {
  results::CampaignResults campaign;
  campaign.name = "domain_resolution";
  results::ProfileResults profile;
  profile.name = "adaptive";
  const CampaignContext alone{campaign, profile, {}, "figs", nullptr};
  CHECK(alone.figure_name("traces") == (std::filesystem::path("figs") / "domain_resolution_adaptive_traces.png").string());
  const CampaignContext tagged{campaign, profile, {}, "figs", nullptr, "03_domain_resolution_30s"};
  CHECK(tagged.figure_name("traces") ==
        (std::filesystem::path("figs") / "domain_resolution_adaptive_03_domain_resolution_30s_traces.png").string());
  CHECK(alone.campaign_label() == "domain_resolution");
  CHECK(tagged.campaign_label() == "domain_resolution in 03_domain_resolution_30s");
}
