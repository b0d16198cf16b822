// A state saved before a key joined the resolved scene is still the same run's state, but only when
// the key holds what runs without it did.
#include <catch2/catch.hpp>

#include <string>

#include "solver/simulation/scene_compatibility.hpp"

using cfddem::simulation::differ_only_by_keys_added_as_before;

namespace {
const std::string kOld = R"({"gas": {"simple": {"residual_tolerance": 0.001}}, "probes": {"lines": []}})";
}

TEST_CASE("keys added empty or with the old behaviour are no difference", "[simulation][checkpoint]") {
  CHECK(differ_only_by_keys_added_as_before(kOld, kOld));
  CHECK(differ_only_by_keys_added_as_before(
      kOld, R"({"gas": {"simple": {"residual_tolerance": 0.001, "algorithm": "simple"}}, "probes": {"lines": [], "planes": []}})"));
}

TEST_CASE("an added key that changes the physics, or any changed value, is a difference", "[simulation][checkpoint]") {
  CHECK_FALSE(differ_only_by_keys_added_as_before(
      kOld, R"({"gas": {"simple": {"residual_tolerance": 0.001, "algorithm": "simplec"}}, "probes": {"lines": []}})"));
  CHECK_FALSE(differ_only_by_keys_added_as_before(
      kOld, R"({"gas": {"simple": {"residual_tolerance": 0.001}}, "probes": {"lines": [], "planes": [{"name": "a"}]}})"));
  CHECK_FALSE(differ_only_by_keys_added_as_before(
      kOld, R"({"gas": {"simple": {"residual_tolerance": 0.0001}}, "probes": {"lines": []}})"));
  // The old value of a key the new scene dropped, or "simple" somewhere other than the algorithm.
  CHECK_FALSE(differ_only_by_keys_added_as_before(kOld, R"({"gas": {"simple": {}}, "probes": {"lines": []}})"));
  CHECK_FALSE(differ_only_by_keys_added_as_before(
      kOld, R"({"gas": {"simple": {"residual_tolerance": 0.001}, "algorithm": "simple"}, "probes": {"lines": []}})"));
  CHECK_FALSE(differ_only_by_keys_added_as_before(kOld, "not json"));
}
