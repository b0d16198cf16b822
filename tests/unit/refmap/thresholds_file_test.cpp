#include <catch2/catch.hpp>

#include "solver/core/input_error.hpp"
#include "studies/refmap/domain_advice.hpp"
#include "studies/refmap/thresholds_file.hpp"

using namespace cfddem::refmap;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
json measured() {
  return json::parse(R"({"pcm_cell_to_particle": {"value": 3.5, "band": 0.1},
                         "domain_to_cell": {"value": 15, "band": 1},
                         "min_cell_to_particle": {"value": 1.5, "band": 0.05}})");
}
}  // namespace

TEST_CASE("the seed's thresholds round-trip through their JSON form", "[refmap][thresholds]") {
  const auto t = thresholds_from_json(thresholds_to_json(kSeedThresholds), "t.json");
  CHECK(t.pcm.value == 3.82);
  CHECK(t.domain_resolution.band == 0.92);
  CHECK(t.lower.value == 1.63);
}

TEST_CASE("measured thresholds move the admissible interval", "[refmap][thresholds]") {
  const auto t = thresholds_from_json(measured(), "campaign.json");
  const auto a = advise_domain({0.09, 0.008, 0.5}, 1.545e-3, Dims::three_d, t);
  CHECK(a.cell_size_max.value == Approx(a.domain_size / 15.0));
  CHECK(a.cell_size_min.value == Approx(1.5 * 1.545e-3));
  CHECK(a.alpha_min == Approx(22.5));
}

TEST_CASE("impossible or misspelt thresholds are rejected with their path", "[refmap][thresholds][bad-input]") {
  auto j = measured();
  j["domain_to_cel"] = j["domain_to_cell"];
  CHECK_THROWS_WITH(thresholds_from_json(j, "c.json"), Contains("c.json.domain_to_cel") && Contains("not a known key"));
  j = measured();
  j["pcm_cell_to_particle"]["band"] = 4.0;
  CHECK_THROWS_WITH(thresholds_from_json(j, "c.json"), Contains("c.json.pcm_cell_to_particle.band: '4.0' must lie in"));
  j = measured();
  j["min_cell_to_particle"]["value"] = 3.6;
  CHECK_THROWS_WITH(thresholds_from_json(j, "c.json"), Contains("must be below pcm_cell_to_particle.value"));
  j = measured();
  j.erase("domain_to_cell");
  CHECK_THROWS_WITH(thresholds_from_json(j, "c.json"), Contains("c.json.domain_to_cell: '' is required"));
}
