// Adaptive sweeps (studies/campaign/sweep_refinement.hpp): the grid added between two sweep points,
// when refinement stops, and a whole refining campaign against a criterion of known threshold.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "solver/core/input_error.hpp"
#include "solver/core/json_object.hpp"
#include "studies/campaign/campaign_runner.hpp"
#include "studies/campaign/result_store.hpp"
#include "studies/campaign/sweep_refinement.hpp"
#include "tests/scratch_folder.hpp"
#include "tests/unit/campaign/reference_box_scene.hpp"

using namespace cfddem;
using namespace cfddem::campaign;
using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const json& kScene = cfddem::test::kReferenceBoxScene;

// Every realisable grid of S_c/d_p in (low, high), by a scan 50 times finer than grid_between's.
std::map<std::array<int, 3>, double> grids_in(double low, double high) {
  std::map<std::array<int, 3>, double> out;
  for (int i = 1; i < 20000; ++i) {
    const double t = low + (high - low) * i / 20000;
    try {
      const auto g = grid_for_target(kScene, AxisKind::cell_to_particle, t, "t");
      if (g.cell_to_particle > low && g.cell_to_particle < high) out[g.cells] = g.cell_to_particle;
    } catch (const core::InputError&) {
    }
  }
  return out;
}

analysis::CriticalRatio bracket(double fail, double pass, std::vector<double> undecided = {}) {
  analysis::CriticalRatio r;
  r.found = true;
  r.last_failing = fail;
  r.first_passing = pass;
  r.value = 0.5 * (fail + pass);
  r.uncertainty = 0.5 * (pass - fail);
  r.undecided = std::move(undecided);
  return r;
}

}  // namespace

TEST_CASE("the grid added lies inside the bracket, is new, and is the one nearest its middle", "[campaign][refine]") {
  const double low = 2.4, high = 3.9;
  const auto all = grids_in(low, high);
  REQUIRE(all.size() >= 3);
  const auto chosen = grid_between(kScene, AxisKind::cell_to_particle, low, high, {});
  REQUIRE(chosen);
  const auto& grid = chosen->grid;
  CHECK(grid.cell_to_particle > low);
  CHECK(grid.cell_to_particle < high);
  CHECK(all.count(grid.cells) == 1);
  for (const auto& [cells, ratio] : all) CHECK(std::abs(grid.cell_to_particle - 3.15) <= std::abs(ratio - 3.15) + 1e-12);
  // Its target picks it, and so does the short form a run id shows.
  CHECK(grid_for_target(kScene, AxisKind::cell_to_particle, chosen->target, "t").cells == grid.cells);
  const double t = short_target(kScene, AxisKind::cell_to_particle, *chosen);
  CHECK(grid_for_target(kScene, AxisKind::cell_to_particle, t, "t").cells == grid.cells);
  // Taken grids are skipped, until none is left.
  std::vector<std::array<int, 3>> taken{grid.cells};
  const auto next = grid_between(kScene, AxisKind::cell_to_particle, low, high, taken);
  REQUIRE(next);
  CHECK(next->grid.cells != grid.cells);
  for (const auto& [cells, ratio] : all) taken.push_back(cells);
  CHECK_FALSE(grid_between(kScene, AxisKind::cell_to_particle, low, high, taken));
}

TEST_CASE("refinement bisects the widest gap and stops for a stated reason", "[campaign][refine]") {
  const RefineSettings s{"ratio", 0.1, 3};
  std::vector<std::pair<double, double>> asked;
  const auto between = [&](double a, double b) {
    asked.emplace_back(a, b);
    return std::optional<double>(0.5 * (a + b));
  };
  // 2.38 fails, 3.3 undecided, 3.82 passes: the widest gap is 2.38-3.3.
  const auto step = next_refinement(bracket(2.38, 3.82, {3.3}), {2.38, 3.3, 3.82, 4.6}, s, 0, between);
  REQUIRE(step.target);
  CHECK(*step.target == Approx(2.84));
  CHECK(asked.front() == std::pair{2.38, 3.3});
  // A gap without a grid gives way to the next.
  const auto only_upper = [](double a, double b) { return a < 3.0 ? std::nullopt : std::optional<double>(0.5 * (a + b)); };
  CHECK(*next_refinement(bracket(2.38, 3.82, {3.3}), {2.38, 3.3, 3.82}, s, 0, only_upper).target == Approx(3.56));
  const auto none = [](double, double) { return std::optional<double>(); };
  const auto stuck = next_refinement(bracket(2.38, 3.82), {2.38, 3.82}, s, 0, none);
  CHECK_FALSE(stuck.target);
  CHECK_THAT(stuck.stopped, Contains("no realisable grid"));
  CHECK_THAT(next_refinement(bracket(3.3, 3.45), {3.3, 3.45}, s, 0, between).stopped, Contains("narrow enough"));
  CHECK_THAT(next_refinement(bracket(2.38, 3.82), {2.38, 3.82}, s, 3, between).stopped, Contains("max_added (3)"));
  analysis::CriticalRatio nothing;
  nothing.note = "every point passes";
  CHECK_THAT(next_refinement(nothing, {2.38, 3.82}, s, 0, between).stopped, Contains("every point passes"));
}

namespace {

// Lands every task at once, as a finished run with nothing in it: the judge below needs only the plan.
class InstantExecutor : public Executor {
 public:
  std::size_t executed = 0;
  void execute(const std::vector<RunTask>& tasks, const ExecutionEvents& events) override {
    for (const auto& t : tasks) {
      events.started(t);
      events.finished(t, {t.id, true, 0, 1.0, ""});
      ++executed;
    }
  }
};

// A criterion that passes above `threshold` (exactly: no undecided points).
SweepJudge threshold_judge(const fs::path& out, double threshold) {
  return [=] {
    const json plan = core::read_json_file(out / "sweep" / "plan.json", "plan");
    const ResultStore store(out, "sweep");
    std::vector<analysis::SweepPoint> points;
    for (const auto& r : plan.at("runs")) {
      if (store.state(r.at("id")) != RunState::done) continue;
      const double ratio = r.at("parameters").at("ratio").at("cell_to_particle");
      points.emplace_back(ratio, ratio > threshold);
    }
    return analysis::critical_ratio(points);
  };
}

CampaignSpec refining_campaign(const fs::path& dir, json refine) {
  std::ofstream(dir / "scene.json") << kScene.dump();
  const json c{{"name", "refined"},
               {"study", "pcm_critical"},
               {"base_scene", "scene.json"},
               {"axes", {{{"name", "ratio"}, {"cell_to_particle", {2.38, 4.6}}}}},
               {"profiles", {{"sweep", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}, {"refine", std::move(refine)}}}}}};
  return parse_campaign(c, dir / "campaign.json");
}

}  // namespace

TEST_CASE("a refining sweep brackets a known threshold as tightly as the grids allow", "[campaign][refine]") {
  const fs::path dir = test::scratch_folder("refine");
  const double threshold = 3.1;
  const auto c = refining_campaign(dir, {{"axis", "ratio"}, {"half_width", 0.001}, {"max_added", 20}});
  InstantExecutor executor;
  std::ostringstream progress;
  run_campaign(c, dir / "out", "sweep", executor, progress, {}, threshold_judge(dir / "out", threshold));
  const json record = core::read_json_file(dir / "out" / "sweep" / "refinement.json", "refinement");
  INFO(record.dump(2));
  const auto last = record.at("rounds").back().at("bracket");
  const double fail = last.at(0), pass = last.at(1);
  CHECK(fail < threshold);
  CHECK(pass > threshold);
  // The tightest bracket: no realisable grid lies strictly between its ends.
  CHECK(grids_in(fail, pass).empty());
  CHECK_THAT(record.at("stopped").get<std::string>(), Contains("no realisable grid"));
  // Bisection: a few points for a bracket that began 2.2 wide.
  CHECK(record.at("added").size() <= 8);
  CHECK(executor.executed == 2 + record.at("added").size());
  // A second call plans the added points again and runs nothing.
  InstantExecutor again;
  run_campaign(c, dir / "out", "sweep", again, progress, {}, threshold_judge(dir / "out", threshold));
  CHECK(again.executed == 0);
  // It keeps the earlier rounds and adds its own judgement, which adds nothing.
  const json later = core::read_json_file(dir / "out" / "sweep" / "refinement.json", "refinement");
  CHECK(later.at("added") == record.at("added"));
  REQUIRE(later.at("rounds").size() == record.at("rounds").size() + 1);
  CHECK(later.at("rounds").back().at("added").is_null());
  CHECK(later.at("rounds").back().at("bracket") == last);
}

TEST_CASE("a sweep stops refining once its bracket is as narrow as asked", "[campaign][refine]") {
  const fs::path dir = test::scratch_folder("refine-wide");
  const auto c = refining_campaign(dir, {{"axis", "ratio"}, {"half_width", 0.3}});
  InstantExecutor executor;
  std::ostringstream progress;
  run_campaign(c, dir / "out", "sweep", executor, progress, {}, threshold_judge(dir / "out", 3.1));
  const json record = core::read_json_file(dir / "out" / "sweep" / "refinement.json", "refinement");
  const auto last = record.at("rounds").back().at("bracket");
  CHECK(0.5 * (last.at(1).get<double>() - last.at(0).get<double>()) <= 0.3);
  CHECK_THAT(record.at("stopped").get<std::string>(), Contains("narrow enough"));
  CHECK_THAT(progress.str(), Contains("refinement of ratio stops"));
  const json status = campaign_status(dir / "out").at("profiles").at("sweep").at("refinement");
  CHECK(status.at("added") == record.at("added"));
  CHECK(status.at("rounds") == record.at("rounds").size());
  CHECK_THAT(status.at("stopped").get<std::string>(), Contains("narrow enough"));
}

TEST_CASE("refine is checked against the study and its axis", "[campaign][refine]") {
  const fs::path dir = test::scratch_folder("refine-bad");
  std::ofstream(dir / "scene.json") << kScene.dump();
  json c{{"name", "refined"},
         {"study", "pcm_critical"},
         {"base_scene", "scene.json"},
         {"axes", {{{"name", "ratio"}, {"cell_to_particle", {2.38, 4.6}}}, {{"name", "dr"}, {"domain_to_cell", {10, 20}}}}},
         {"profiles", {{"sweep", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}}}}}};
  const auto with = [&](json refine) {
    json d = c;
    d["profiles"]["sweep"]["refine"] = std::move(refine);
    return d;
  };
  CHECK_THROWS_WITH(parse_campaign(with({{"axis", "dr"}, {"half_width", 0.1}}), dir / "c.json"),
                    Contains("must be a cell_to_particle axis"));
  CHECK_THROWS_WITH(parse_campaign(with({{"axis", "nope"}, {"half_width", 0.1}}), dir / "c.json"),
                    Contains("is not an axis"));
  CHECK_THROWS_WITH(parse_campaign(with({{"axis", "ratio"}, {"half_width", -1}}), dir / "c.json"), Contains("half_width"));
  CHECK_THROWS_WITH(parse_campaign(with({{"axis", "ratio"}, {"half_width", 0.1}, {"max_added", 2.5}}), dir / "c.json"),
                    Contains("whole number"));
  json generic = with({{"axis", "ratio"}, {"half_width", 0.1}});
  generic["study"] = "generic";
  CHECK_THROWS_WITH(parse_campaign(generic, dir / "c.json"), Contains("pcm_critical, domain_resolution or lower_limit"));
}

TEST_CASE("a selection runs its runs of a sweep and leaves the refinement for a whole call",
          "[campaign][refine][select]") {
  const fs::path dir = test::scratch_folder("refine-only");
  const auto c = refining_campaign(dir, {{"axis", "ratio"}, {"half_width", 0.001}, {"max_added", 20}});
  const auto plan = plan_runs(c, "sweep");
  REQUIRE(plan.size() == 2);
  const std::string coarse = plan[1].id;
  InstantExecutor executor;
  std::ostringstream progress;
  const auto tally = run_campaign(c, dir / "out", "sweep", executor, progress, {}, threshold_judge(dir / "out", 3.1),
                                  RunSelection{{"ratio-4.6"}});
  CHECK(executor.executed == 1);
  CHECK(tally.done == 1);
  CHECK(ResultStore(dir / "out", "sweep").state(coarse) == RunState::done);
  CHECK(ResultStore(dir / "out", "sweep").state(plan[0].id) == RunState::pending);
  CHECK_THAT(progress.str(), Contains("waits for a call that runs the whole sweep"));
  CHECK_FALSE(fs::exists(dir / "out" / "sweep" / "refinement.json"));
  // The whole call that follows runs the other point only, then refines.
  InstantExecutor rest;
  run_campaign(c, dir / "out", "sweep", rest, progress, {}, threshold_judge(dir / "out", 3.1));
  const json record = core::read_json_file(dir / "out" / "sweep" / "refinement.json", "refinement");
  CHECK(rest.executed == 1 + record.at("added").size());
  CHECK_FALSE(record.at("added").empty());
}

TEST_CASE("a selection that matches no run is refused before anything is written", "[campaign][select]") {
  const fs::path dir = test::scratch_folder("only-none");
  const auto c = refining_campaign(dir, {{"axis", "ratio"}, {"half_width", 0.3}});
  InstantExecutor executor;
  std::ostringstream progress;
  CHECK_THROWS_AS(run_campaign(c, dir / "out", "sweep", executor, progress, {}, {}, RunSelection{{"ratio-9.9"}}),
                  core::InputError);
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(executor.executed == 0);
}
