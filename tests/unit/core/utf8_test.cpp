#include <catch2/catch.hpp>

#include <string>

#include "solver/core/utf8.hpp"

using cfddem::core::is_utf8;

TEST_CASE("well-formed UTF-8 is accepted: ASCII and two to four byte forms", "[utf8]") {
  CHECK(is_utf8(""));
  CHECK(is_utf8("Tsuji et al."));
  CHECK(is_utf8("M\xc3\xbcller"));               // ü
  CHECK(is_utf8("2 \xc2\xb5m"));                 // µ
  CHECK(is_utf8("\xe2\x82\xac"));                // €
  CHECK(is_utf8("\xf0\x9f\x98\x80"));            // U+1F600
  CHECK(is_utf8("\xf4\x8f\xbf\xbf"));            // U+10FFFF, the last code point
}

TEST_CASE("ill-formed UTF-8 is refused: Latin-1, truncation, overlong forms, surrogates", "[utf8]") {
  CHECK_FALSE(is_utf8("M\xfcller"));             // Latin-1 ü
  CHECK_FALSE(is_utf8("\xc3"));                  // a lead byte at the end
  CHECK_FALSE(is_utf8("\xe2\x82"));              // a three-byte form cut short
  CHECK_FALSE(is_utf8("\x80"));                  // a continuation byte alone
  CHECK_FALSE(is_utf8("\xc0\xaf"));              // overlong '/'
  CHECK_FALSE(is_utf8("\xe0\x80\xaf"));          // overlong '/' in three bytes
  CHECK_FALSE(is_utf8("\xed\xa0\x80"));          // U+D800, a surrogate
  CHECK_FALSE(is_utf8("\xf4\x90\x80\x80"));      // U+110000, beyond the last code point
  CHECK_FALSE(is_utf8("\xf8\x88\x80\x80\x80"));  // a five-byte form
  CHECK_FALSE(is_utf8(std::string("a\xc3\x28", 3)));  // a lead byte before ASCII
}
