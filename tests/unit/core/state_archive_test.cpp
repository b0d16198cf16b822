// The seal of a state file (solver/core/state_archive.hpp): every damaged copy of a small state is
// refused, checked by brute force over every bit, every length and appended bytes; the checksum is
// CRC-32 (zlib's, IEEE 802.3), whose published check value for "123456789" is 0xCBF43926.
#include <catch2/catch.hpp>

#include <cstring>

#include "solver/core/input_error.hpp"
#include "solver/core/state_archive.hpp"

using namespace cfddem::core;
using Catch::Matchers::Contains;

namespace {
std::string small_state() {
  StateWriter out;
  out.section("particles");
  out.values(std::vector<double>{0.5, -1.25, 3e-7});
  out.values(std::vector<Vec3>{Vec3(1, 2, 3)});
  out.value(std::int64_t{42});
  out.text("end");
  return out.sealed();
}

std::string refusal(std::string bytes) {
  try {
    StateReader in(std::move(bytes), "checkpoint.bin");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("the seal is the payload's length and its CRC-32", "[state]") {
  StateWriter out;
  for (const char c : std::string("123456789")) out.value(c);
  const std::string sealed = out.sealed();
  REQUIRE(sealed.size() == 9 + kSealBytes);
  CHECK(sealed.substr(0, 9) == "123456789");
  CHECK(sealed.substr(9, kSealTag.size()) == kSealTag);
  std::uint64_t length = 0;
  std::uint32_t crc = 0;
  std::memcpy(&length, sealed.data() + 9 + kSealTag.size(), sizeof length);
  std::memcpy(&crc, sealed.data() + 9 + kSealTag.size() + sizeof length, sizeof crc);
  CHECK(length == 9);
  CHECK(crc == 0xCBF43926u);
  CHECK(out.checksum() == 0xCBF43926u);  // what cfddem-bench prints of a record's end particles
}

TEST_CASE("a sealed state reads back bit for bit", "[state]") {
  StateReader in(small_state(), "checkpoint.bin");
  in.section("particles");
  std::vector<double> x;
  std::vector<Vec3> v;
  in.values(x, "x", 3);
  in.values(v, "v", 1);
  CHECK(x == std::vector<double>{0.5, -1.25, 3e-7});
  CHECK(v[0] == Vec3(1, 2, 3));
  CHECK(in.value<std::int64_t>() == 42);
  CHECK(in.text() == "end");
  CHECK(in.at_end());
}

TEST_CASE("every flipped bit, every truncation and every extension is refused", "[state][bad-input]") {
  const std::string good = small_state();
  REQUIRE(refusal(good).empty());
  int accepted = 0;
  for (std::size_t byte = 0; byte < good.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bad = good;
      bad[byte] = static_cast<char>(bad[byte] ^ (1 << bit));
      const std::string why = refusal(bad);
      accepted += why.empty();
      if (byte < good.size() - kSealBytes && !why.empty()) CHECK_THAT(why, Contains("checkpoint.bin") && Contains("a byte has changed"));
    }
  }
  CHECK(accepted == 0);
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::string why = refusal(good.substr(0, n));
    CHECK_THAT(why, Contains("checkpoint.bin") && Contains("is damaged"));
  }
  for (const std::string& tail : {std::string(1, '\0'), std::string("CFDDEMCK"), std::string(64, 'x')}) {
    CHECK_THAT(refusal(good + tail), Contains("truncated or extended"));
  }
}
