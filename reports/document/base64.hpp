#pragma once
// RFC 4648 base64 (standard alphabet, padded), for data: URIs of embedded figures.
#include <string>
#include <string_view>

namespace cfddem::document {

std::string base64(std::string_view bytes);

}  // namespace cfddem::document
