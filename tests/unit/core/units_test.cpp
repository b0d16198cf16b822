#include <catch2/catch.hpp>

#include "solver/core/input_error.hpp"
#include "solver/core/units.hpp"

using namespace cfddem::core;
using Catch::Matchers::Contains;

TEST_CASE("lengths carry their unit into metres", "[units]") {
  CHECK(parse_length("1.545mm", "--dp") == Approx(1.545e-3).epsilon(1e-15));
  CHECK(parse_length("0.5", "--dp") == 0.5);
  CHECK(parse_length("2cm", "--dp") == Approx(0.02).epsilon(1e-15));
  CHECK(parse_length("150um", "--dp") == Approx(150e-6).epsilon(1e-15));
  CHECK(parse_length("150\xc2\xb5m", "--dp") == Approx(150e-6).epsilon(1e-15));
  CHECK(parse_length("1.5e-3m", "--dp") == Approx(1.5e-3).epsilon(1e-15));
  CHECK(parse_length("1e0mm", "--dp") == Approx(1e-3).epsilon(1e-15));
}

TEST_CASE("a unit on the last length applies to all three", "[units]") {
  const auto d = parse_length_triple("90x8x500mm", "--domain");
  CHECK(d[0] == Approx(0.09));
  CHECK(d[1] == Approx(0.008));
  CHECK(d[2] == Approx(0.5));
  const auto mixed = parse_length_triple("9cmx8mmx0.5m", "--domain");
  CHECK(mixed[0] == Approx(0.09));
  CHECK(mixed[1] == Approx(0.008));
  CHECK(mixed[2] == Approx(0.5));
  const auto bare = parse_length_triple("0.09x0.008x0.5", "--domain");
  CHECK(bare[2] == 0.5);
}

TEST_CASE("bad lengths name the field, the value and the rule", "[units][bad-input]") {
  const auto fails_with = [](const char* text, const char* rule) {
    INFO(text);
    CHECK_THROWS_WITH(parse_length(text, "--dp"), Contains("--dp") && Contains(rule));
  };
  fails_with("0", "positive");
  fails_with("-1mm", "positive");
  fails_with("0mm", "positive");
  fails_with("abc", "is not a number");
  fails_with("1.5in", "unknown unit 'in'");
  fails_with("mm", "not a number");
  fails_with("", "not a number");
  fails_with("1.2.3mm", "not a number");
  fails_with("1e999", "out of the range");
  fails_with("1e-400", "out of the range");
  CHECK_THROWS_AS(parse_length("nan", "--dp"), InputError);
  CHECK_THROWS_AS(parse_length("inf", "--dp"), InputError);
  CHECK_THROWS_WITH(parse_length("1.5in", "--dp"), Contains("'1.5in'"));
}

TEST_CASE("bad length triples are rejected", "[units][bad-input]") {
  CHECK_THROWS_WITH(parse_length_triple("90x8mm", "--domain"), Contains("three lengths"));
  CHECK_THROWS_WITH(parse_length_triple("1x2x3x4", "--domain"), Contains("three lengths"));
  CHECK_THROWS_WITH(parse_length_triple("90x8mmx500", "--domain"), Contains("unit on some lengths only"));
  CHECK_THROWS_WITH(parse_length_triple("90x0x500mm", "--domain"), Contains("positive"));
  CHECK_THROWS_WITH(parse_length_triple("90xx500mm", "--domain"), Contains("not a number"));
}

TEST_CASE("cell counts are whole and positive", "[units]") {
  CHECK(parse_count_triple("36x3x200", "--cells") == Count3{36, 3, 200});
  CHECK(parse_count_triple("1x1x1", "--cells") == Count3{1, 1, 1});
  CHECK_THROWS_WITH(parse_count_triple("0x3x200", "--cells"), Contains("--cells") && Contains("between 1"));
  CHECK_THROWS_WITH(parse_count_triple("-1x3x200", "--cells"), Contains("between 1"));
  CHECK_THROWS_WITH(parse_count_triple("1.5x3x200", "--cells"), Contains("whole"));
  CHECK_THROWS_WITH(parse_count_triple("36x3", "--cells"), Contains("three cell counts"));
  CHECK_THROWS_WITH(parse_count_triple("axbxc", "--cells"), Contains("whole"));
  CHECK_THROWS_WITH(parse_count_triple("99999999999999999999x1x1", "--cells"), Contains("whole"));
  CHECK_THROWS_WITH(parse_count_triple("2000000x1x1", "--cells"), Contains("between 1 and 1000000"));
}

TEST_CASE("messages stay on one printable line", "[units][bad-input]") {
  CHECK(printable("a\nb\x01\xff") == "a\\x0ab\\x01\\xff");
  const std::string long_value(200, 'q');
  CHECK(printable(long_value).size() == 83);
  const InputError e("--dp", "1\n2", "must be a positive length");
  CHECK(std::string(e.what()) == "--dp: '1\\x0a2' must be a positive length");
}
