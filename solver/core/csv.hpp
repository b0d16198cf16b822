#pragma once
// Comma-separated values as RFC 4180 writes them (double quotes around fields that hold
// commas or quotes, "" for a quote), one record per line.
#include <string>
#include <string_view>
#include <vector>

namespace cfddem::core {

// Splits one record; throws InputError naming `where` (e.g. "table4.csv:12") on an
// unterminated quote or text after a closing quote.
std::vector<std::string> split_csv_record(std::string_view line, std::string_view where);

// Quotes a field only when it needs it.
std::string csv_field(std::string_view value);

}  // namespace cfddem::core
