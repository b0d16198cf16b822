#include <catch2/catch.hpp>

#include "solver/core/csv.hpp"
#include "solver/core/input_error.hpp"

using namespace cfddem::core;

TEST_CASE("CSV records split on commas outside quotes", "[csv]") {
  using V = std::vector<std::string>;
  CHECK(split_csv_record("a,b,,c", "f:1") == V{"a", "b", "", "c"});
  CHECK(split_csv_record("a,\"b, c\",d", "f:1") == V{"a", "b, c", "d"});
  CHECK(split_csv_record("\"say \"\"hi\"\"\",x\r", "f:1") == V{"say \"hi\"", "x"});
  CHECK(split_csv_record("", "f:1") == V{""});
  CHECK(split_csv_record("a,", "f:1") == V{"a", ""});
}

TEST_CASE("malformed quoting is an error naming the place", "[csv][bad-input]") {
  CHECK_THROWS_WITH(split_csv_record("a,\"open", "t.csv:7"), Catch::Matchers::StartsWith("t.csv:7:") &&
                                                                  Catch::Matchers::Contains("unterminated"));
  CHECK_THROWS_WITH(split_csv_record("\"a\"b,c", "t.csv:8"), Catch::Matchers::Contains("after a closing quote"));
}

TEST_CASE("fields are quoted only when needed and round-trip", "[csv]") {
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("a,b") == "\"a,b\"");
  const std::string tricky = "say \"x\", then y";
  CHECK(split_csv_record(csv_field(tricky) + "," + csv_field("z"), "f") == std::vector<std::string>{tricky, "z"});
}
