#include <catch2/catch.hpp>

#include "solver/core/json_object.hpp"

using namespace cfddem::core;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {
const json kScene = json::parse(R"({
  "grid": {"cells": [36, 3, 200], "clamp": 0.35},
  "gas": {"density": 1.125, "viscosity": 1.8e-5, "scheme": "quick"},
  "duration": 10, "name": "bed", "restart": true
})");
}

TEST_CASE("values are read typed, with defaults", "[json]") {
  JsonObject scene(kScene, "scene");
  auto gas = scene.object("gas");
  CHECK(gas.positive("density") == 1.125);
  CHECK(gas.positive("viscosity") == 1.8e-5);
  CHECK(gas.choice("scheme", {"quick", "muscl"}) == "quick");
  CHECK(gas.number("gravity", -9.81) == -9.81);
  gas.finish();
  auto grid = scene.object("grid");
  CHECK(grid.numbers("cells", 3) == std::vector<double>{36, 3, 200});
  CHECK(grid.in_range("clamp", 0.0, 1.0) == 0.35);
  grid.finish();
  CHECK(scene.integer("duration", 1, 100) == 10);
  CHECK(scene.text("name") == "bed");
  CHECK(scene.boolean("restart", false));
  CHECK_FALSE(scene.optional_object("probes"));
  CHECK_NOTHROW(scene.finish());
}

TEST_CASE("an unknown key is rejected with its full path", "[json][bad-input]") {
  const json j = json::parse(R"({"grid": {"cels": [1, 1, 1]}})");
  JsonObject scene(j, "scene");
  auto grid = scene.object("grid");
  grid.optional("cells");
  CHECK_THROWS_WITH(grid.finish(), Contains("scene.grid.cels: '[1,1,1]' is not a known key (known: cells)"));
  CHECK_NOTHROW(scene.finish());
}

TEST_CASE("wrong types, ranges and missing keys name the path and the rule", "[json][bad-input]") {
  const json j = json::parse(R"({"a": "x", "b": -1, "c": 1.5, "d": [1, 2], "e": 7, "f": "pcmm", "g": 3})");
  JsonObject o(j, "scene.gas");
  CHECK_THROWS_WITH(o.number("a"), Contains("scene.gas.a: 'x' must be a number"));
  CHECK_THROWS_WITH(o.positive("b"), Contains("scene.gas.b: '-1' must be positive"));
  CHECK_THROWS_WITH(o.in_range("c", 0, 1), Contains("scene.gas.c: '1.5' must lie in [0, 1]"));
  CHECK_THROWS_WITH(o.numbers("d", 3), Contains("must be an array of 3 numbers"));
  CHECK_THROWS_WITH(o.integer("e", 1, 5), Contains("scene.gas.e: '7' must lie in [1, 5]"));
  CHECK_THROWS_WITH(o.integer("c", 1, 5), Contains("must be a whole number"));
  const json counts = json::parse(R"({"n": 20.0, "big": 1e300, "neg": -3.0})");
  JsonObject c(counts, "scene.coupling");
  CHECK(c.integer("n", 1, 1000) == 20);  // the rule grid.cells follows: 20.0 is a whole number
  CHECK_THROWS_WITH(c.integer("big", 1, 1000), Contains("scene.coupling.big: '1e+300' must lie in [1, 1000]"));
  CHECK_THROWS_WITH(c.integer("neg", 1, 1000), Contains("must lie in [1, 1000]"));
  CHECK_THROWS_WITH(o.choice("f", {"pcm", "exact"}), Contains("scene.gas.f: 'pcmm' must be one of pcm, exact"));
  CHECK_THROWS_WITH(o.text("missing"), Contains("scene.gas.missing: '' is required and missing"));
  CHECK_THROWS_WITH(o.boolean("g", false), Contains("must be true or false"));
  CHECK_THROWS_WITH(JsonObject(json::array(), "scene"), Contains("scene: '[]' must be a JSON object"));
}

TEST_CASE("syntax errors are input errors naming the source", "[json][bad-input]") {
  CHECK_THROWS_WITH(parse_json_text("{\"a\": 1,}", "bed.json"), Contains("bed.json: '' is not valid JSON"));
  CHECK_THROWS_WITH(parse_json_text("{\"a\": 1e999}", "bed.json"), Contains("not valid JSON"));
  CHECK_THROWS_WITH(parse_json_text("{\"a\": \"\xff\"}", "bed.json"), Contains("not valid JSON"));
  CHECK_THROWS_AS(read_json_file("/nonexistent.json", "SCENE"), InputError);
  CHECK(parse_json_text("{\"a\": [1, 2]}", "x").at("a").size() == 2);
}

TEST_CASE("a key given twice in one object is refused, the same key in two objects is not", "[json][bad-input]") {
  CHECK_THROWS_WITH(parse_json_text(R"({"a": 1, "b": {"c": 2}, "a": 3})", "s.json"),
                    Contains("s.json: 'a' is a key given twice in one object"));
  CHECK_THROWS_WITH(parse_json_text(R"({"b": [{"c": 1, "c": 2}]})", "s.json"), Contains("'c' is a key given twice"));
  CHECK(parse_json_text(R"({"a": {"a": 1}, "b": [{"a": 2}, {"a": 3}]})", "s.json").at("b").size() == 2);
}

TEST_CASE("a syntax error says where and why, without nlohmann's prefixes", "[json][bad-input]") {
  CHECK_THROWS_WITH(parse_json_text("{\"a\": \"\xff\"}", "bed.json"),
                    Contains("bed.json: '' is not valid JSON: line 1, column 8: invalid string: ill-formed UTF-8 byte"));
  CHECK_THROWS_WITH(parse_json_text("{\"a\": NaN}", "bed.json"), Contains("line 1, column 7: invalid literal"));
}

TEST_CASE("nesting is bounded while parsing, so no deep input can exhaust the stack", "[json][bad-input]") {
  const auto nested = [](int levels) { return std::string(levels, '[') + std::string(levels, ']'); };
  CHECK(parse_json_text(nested(kMaxJsonDepth), "deep.json").is_array());
  CHECK_THROWS_WITH(parse_json_text(nested(kMaxJsonDepth + 1), "deep.json"),
                    Contains("deep.json: 'depth 65' is nested too deeply") && Contains("at most 64 levels"));
  // The crash this guards against: an unknown key holding 100,000 levels, dumped into the message.
  const std::string scene = "{\"name\": \"bed\", \"gr\": " + nested(100000) + "}";
  CHECK_THROWS_WITH(parse_json_text(scene, "scene.json"), Contains("nested too deeply"));
  CHECK_THROWS_WITH(parse_json_text("{\"a\": {\"b\": " + nested(kMaxJsonDepth - 1) + "}}", "deep.json"), Contains("depth 65"));
}

TEST_CASE("a message shows a bounded start of the value and escapes the key", "[json][bad-input]") {
  const json big = parse_json_text("{\"gr\\u0001id\": [\"" + std::string(100000, 'a') + "\"]}", "scene.json");
  JsonObject scene(big, "scene");
  try {
    scene.finish();
    FAIL("an unknown key was accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK_THAT(what, Contains("scene.gr\\x01id: '[\"aaa") && Contains("...' is not a known key"));
    CHECK(what.size() < 200);
  }
  const json list = json::object({{"list", json::array({1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1})}});
  JsonObject listed(list, "scene");
  CHECK_THROWS_WITH(listed.finish(), Contains("scene.list: 'an array of 17 entries' is not a known key"));
  const std::string nul_key = std::string("gr") + '\0' + "id";
  const json nul = json::object({{nul_key, 1}});
  JsonObject with_nul(nul, "scene");
  CHECK_THROWS_WITH(with_nul.finish(), Contains("scene.gr\\x00id: '1' is not a known key"));
}
