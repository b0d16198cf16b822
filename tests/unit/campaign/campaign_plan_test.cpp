#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "solver/core/input_error.hpp"
#include "studies/campaign/campaign_spec.hpp"
#include "studies/campaign/run_plan.hpp"
#include "tests/scratch_folder.hpp"
#include "tests/unit/campaign/reference_box_scene.hpp"

using namespace cfddem::campaign;
using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
const json& kScene = cfddem::test::kReferenceBoxScene;

fs::path folder() {
  static const fs::path p = cfddem::test::scratch_folder("campaign-plan");
  std::ofstream(p / "scene.json") << kScene.dump();
  return p;
}

json campaign(json axes) {
  return {{"name", "sweep"}, {"base_scene", "scene.json"}, {"axes", std::move(axes)},
          {"profiles", {{"quick", {{"duration", 1.0}, {"statistics", {0.5, 1.0}}}}}}};
}

CampaignSpec spec(json axes) { return parse_campaign(campaign(std::move(axes)), folder() / "c.json"); }
}  // namespace

TEST_CASE("axes expand into their product with stable, distinct ids", "[campaign][plan]") {
  const auto c = spec(json::parse(R"([{"name": "ratio", "cell_to_particle": [1.63, 2.38, 3.82]},
                                       {"name": "method", "path": "/void_fraction/method", "values": ["pcm", "exact"]}])"));
  const auto runs = plan_runs(c, "quick");
  REQUIRE(runs.size() == 6);
  std::set<std::string> ids;
  for (const auto& r : runs) ids.insert(r.id);
  CHECK(ids.size() == 6);
  CHECK(runs[0].id.rfind("ratio-1.63_method-pcm-", 0) == 0);
  CHECK(runs[1].parameters.at("method") == "exact");
  CHECK(runs[1].scene.at("void_fraction").at("method") == "exact");
  CHECK(runs[0].scene.at("time").at("duration") == 1.0);
  CHECK(runs[0].scene.at("statistics").at("window") == json::array({0.5, 1.0}));
  // Same parameters, same ids, every time.
  const auto again = plan_runs(spec(json::parse(R"([{"name": "ratio", "cell_to_particle": [1.63, 2.38, 3.82]},
      {"name": "method", "path": "/void_fraction/method", "values": ["pcm", "exact"]}])")), "quick");
  for (std::size_t i = 0; i < runs.size(); ++i) CHECK(again[i].id == runs[i].id);
}

TEST_CASE("a grid target picks the nearest grid and records the realised ratios", "[campaign][grid]") {
  const auto runs = plan_runs(spec(json::parse(R"([{"name": "ratio", "cell_to_particle": [2.38, 7.41]}])")), "quick");
  for (const auto& r : runs) {
    const auto p = r.parameters.at("ratio");
    const auto cells = r.scene.at("grid").at("cells").get<std::array<int, 3>>();
    const double sc = std::cbrt(0.09 / cells[0] * 0.008 / cells[1] * 0.5 / cells[2]);
    CHECK(p.at("cell_to_particle").get<double>() == Approx(sc / 0.001545));
    CHECK(p.at("cell_to_particle").get<double>() == Approx(p.at("target").get<double>()).epsilon(0.1));
    CHECK(p.at("domain_to_cell").get<double>() == Approx(std::cbrt(0.09 * 0.008 * 0.5) / sc));
  }
  const auto by_domain = plan_runs(spec(json::parse(R"([{"name": "dr", "domain_to_cell": [19.3]}])")), "quick");
  CHECK(by_domain[0].parameters.at("dr").at("domain_to_cell").get<double>() == Approx(19.3).epsilon(0.1));
}

TEST_CASE("bad campaigns are rejected naming the key path", "[campaign][bad-input]") {
  CHECK_THROWS_WITH(plan_runs(spec(json::parse(R"([{"name": "m", "path": "/void_fraction/methd", "values": ["pcm"]}])")),
                              "quick"),
                    Contains("campaign.axes[0].path: '/void_fraction/methd' does not exist in the base scene"));
  CHECK_THROWS_WITH(spec(json::parse(R"([{"name": "m", "path": "/a", "values": []}])")),
                    Contains("campaign.axes[0].values: '[]' must be a non-empty array"));
  CHECK_THROWS_WITH(spec(json::array()), Contains("campaign.axes: '[]' must be a non-empty array"));
  CHECK_THROWS_WITH(spec(json::parse(R"([{"name": "r", "cell_to_particle": [-1]}])")), Contains("positive ratios"));
  CHECK_THROWS_WITH(spec(json::parse(R"([{"name": "r", "cell_to_particle": [2], "path": "/x"}])")),
                    Contains("not a known key"));
  CHECK_THROWS_WITH(plan_runs(spec(json::parse(R"([{"name": "r", "cell_to_particle": [400]}])")), "quick"),
                    Contains("campaign.axes[0].cell_to_particle: '400' cannot be met"));
  CHECK_THROWS_WITH(plan_runs(spec(json::parse(R"([{"name": "r", "cell_to_particle": [2]}])")), "full"),
                    Contains("--profile: 'full' is not a profile"));
  auto bad = campaign(json::parse(R"([{"name": "r", "cell_to_particle": [2]}])"));
  bad["profiles"]["quick"]["statistics"] = {0.5, 2.0};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"), Contains("campaign.profiles.quick.statistics"));
  bad = campaign(json::parse(R"([{"name": "r", "cell_to_particle": [2]}])"));
  bad["axis"] = 1;
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"), Contains("campaign.axis: '1' is not a known key"));
}

TEST_CASE("the stable hash is FNV-1a of the canonical text", "[campaign]") {
  CHECK(stable_hash(json("")) == "07cc7607b4949e25");  // FNV-1a 64 of the two bytes "" (by hand in Python)
  CHECK(stable_hash(json{{"b", 1}, {"a", 2}}) == stable_hash(json{{"a", 2}, {"b", 1}}));  // keys sorted
}

TEST_CASE("a profile sweeps its own axis points and sets scene values", "[campaign][plan][profile]") {
  auto c = campaign(json::parse(R"([{"name": "ratio", "cell_to_particle": [1.63, 2.38, 3.82]},
                                    {"name": "method", "path": "/void_fraction/method", "values": ["pcm", "exact"]}])"));
  c["profiles"]["quick"]["axes"] = {{"ratio", {2.38}}};
  c["profiles"]["quick"]["scene"] = {{"/grid/cells", {9, 1, 50}}, {"/void_fraction/method", "kernel"}};
  c["profiles"]["full"] = {{"duration", 10.0}, {"statistics", {5.0, 10.0}}};
  const auto spec_ = parse_campaign(c, folder() / "c.json");
  const auto quick = plan_runs(spec_, "quick");
  REQUIRE(quick.size() == 2);  // one ratio, both methods: the axis overrides the profile's scene value
  CHECK(quick[0].parameters.at("ratio").at("target") == 2.38);
  CHECK(quick[0].scene.at("void_fraction").at("method") == "pcm");
  CHECK(plan_runs(spec_, "full").size() == 6);
  // The same parameters in another profile are another run.
  CHECK(plan_runs(spec_, "full")[2].id != quick[0].id);

  auto bad = c;
  bad["profiles"]["quick"]["axes"] = {{"ratios", {2.38}}};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"),
                    Contains("campaign.profiles.quick.axes.ratios: 'ratios' is not an axis of this campaign"));
  bad["profiles"]["quick"]["axes"] = {{"ratio", json::array()}};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"), Contains("must be a non-empty array"));
  bad["profiles"]["quick"]["axes"] = {{"ratio", {0}}};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"), Contains("positive ratios"));
  bad = c;
  bad["profiles"]["quick"]["scene"] = {{"/output/vtk_evry", 0}};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"),
                    Contains("campaign.profiles.quick.scene: '/output/vtk_evry' does not exist in the base scene"));
  bad["profiles"]["quick"]["scene"] = {{"output", 0}};
  CHECK_THROWS_WITH(parse_campaign(bad, folder() / "c.json"), Contains("must be JSON pointers"));
}

TEST_CASE("a settled bed named relative to the base scene is found from the runs' folders", "[campaign][plan]") {
  const fs::path dir = folder() / "scenes";
  fs::create_directories(dir);
  json scene = kScene;
  scene["particles"]["initial"] = {{"bed_file", "bed.csv"}};
  std::ofstream(dir / "bed_scene.json") << scene.dump();
  auto c = campaign(json::parse(R"([{"name": "m", "path": "/void_fraction/method", "values": ["pcm"]}])"));
  c["base_scene"] = "scenes/bed_scene.json";
  const auto runs = plan_runs(parse_campaign(c, folder() / "c.json"), "quick");
  const fs::path bed = runs[0].scene.at("particles").at("initial").at("bed_file").get<std::string>();
  CHECK(bed.is_absolute());
  CHECK(bed == fs::absolute(dir / "bed.csv").lexically_normal());
}

TEST_CASE("a patch axis sets several scene values per point and rejects unknown ones", "[campaign][plan][patch]") {
  const auto runs = plan_runs(spec(json::parse(R"([{"name": "variant", "patches": [
      {"void_fraction": {"method": "pcm"}, "grid": {"cells": [9, 1, 50]}},
      {"time": {"duration": 3}}]}])")), "quick");
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].scene.at("void_fraction").at("method") == "pcm");
  CHECK(runs[0].scene.at("grid").at("cells") == json::array({9, 1, 50}));
  CHECK(runs[1].scene.at("void_fraction").at("method") == "exact");
  CHECK(runs[1].scene.at("time").at("duration") == 1.0);  // the profile's duration wins
  CHECK(runs[0].id.rfind("variant-9x1x50_pcm-", 0) == 0);
  CHECK_THROWS_WITH(plan_runs(spec(json::parse(R"([{"name": "v", "patches": [{"void_fraction": {"metod": "pcm"}}]}])")),
                              "quick"),
                    Contains("campaign.axes[0].patches: '/void_fraction/metod' does not exist in the base scene"));
  CHECK_THROWS_WITH(spec(json::parse(R"([{"name": "v", "patches": [3]}])")), Contains("merge patches"));
}

TEST_CASE("editing a profile's duration, window or scene values gives its runs new ids", "[campaign][plan][profile]") {
  auto c = campaign(json::parse(R"([{"name": "m", "path": "/void_fraction/method", "values": ["pcm"]}])"));
  const auto id = [&] { return plan_runs(parse_campaign(c, folder() / "c.json"), "quick")[0].id; };
  const std::string first = id();
  CHECK(id() == first);
  c["profiles"]["quick"]["duration"] = 2.0;
  const std::string longer = id();
  CHECK(longer != first);
  c["profiles"]["quick"]["statistics"] = {0.2, 2.0};
  const std::string window = id();
  CHECK(window != longer);
  c["profiles"]["quick"]["scene"] = {{"/grid/cells", {9, 1, 50}}};
  CHECK(id() != window);
}
