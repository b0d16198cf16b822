#pragma once
// Whether text is well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, at most
// U+10FFFF). Text read from CSV files is checked so that JSON output of it cannot fail later.
#include <string_view>

namespace cfddem::core {

bool is_utf8(std::string_view text);

}  // namespace cfddem::core
