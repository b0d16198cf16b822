#include "solver/core/state_archive.hpp"

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

StateReader::StateReader(std::string bytes, std::string source) : bytes_(std::move(bytes)), source_(std::move(source)) {}

const char* StateReader::take(std::size_t n) {
  if (n > remaining()) fail_truncated("the next value");
  const char* at = bytes_.data() + offset_;
  offset_ += n;
  return at;
}

std::string StateReader::text() {
  const auto n = static_cast<std::size_t>(value<std::uint64_t>());
  if (n > remaining()) fail_truncated("a text");
  return std::string(take(n), n);
}

void StateReader::section(std::string_view name) {
  const std::size_t at = offset_;
  const auto n = static_cast<std::size_t>(value<std::uint64_t>());
  if (n > remaining() || std::string_view(bytes_.data() + offset_, n) != name)
    throw InputError(source_, fmt::format("byte {}", at),
                     fmt::format("is not a cfddem checkpoint of this build: section \"{}\" expected there", name));
  offset_ += n;
}

void StateReader::fail_size(std::string_view what, std::size_t got, long expected) const {
  throw InputError(source_, fmt::format("{} {} values", what, got),
                   fmt::format("does not match the scene, which has {}", expected));
}

void StateReader::fail_truncated(std::string_view what) const {
  throw InputError(source_, fmt::format("{} bytes", bytes_.size()),
                   fmt::format("is truncated: it ends before {} at byte {}", what, offset_));
}

}  // namespace cfddem::core
