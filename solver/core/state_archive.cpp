#include "solver/core/state_archive.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <zlib.h>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

namespace {

std::uint32_t crc32_of(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes at most a uInt per call.
  for (std::size_t at = 0; at < bytes.size(); at += 1u << 30) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - at, 1u << 30);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + at), static_cast<uInt>(n));
  }
  return static_cast<std::uint32_t>(crc);
}

// The payload of sealed bytes, or InputError when the seal is missing or does not match.
std::string unsealed(std::string bytes, const std::string& source) {
  const auto refuse = [&](const std::string& value, std::string_view why) {
    throw InputError(source, value, fmt::format("is damaged and cannot be read: {}", why));
  };
  if (bytes.size() < kSealBytes || std::string_view(bytes).substr(bytes.size() - kSealBytes, kSealTag.size()) != kSealTag)
    refuse(fmt::format("{} bytes", bytes.size()), "it is truncated or extended (it does not end with the seal a complete cfddem state ends with)");
  const std::size_t payload = bytes.size() - kSealBytes;
  std::uint64_t length = 0;
  std::uint32_t crc = 0;
  std::memcpy(&length, bytes.data() + payload + kSealTag.size(), sizeof length);
  std::memcpy(&crc, bytes.data() + payload + kSealTag.size() + sizeof length, sizeof crc);
  if (length != payload) refuse(fmt::format("{} bytes", payload), fmt::format("its seal records {} bytes (truncated or extended)", length));
  if (const std::uint32_t actual = crc32_of(std::string_view(bytes).substr(0, payload)); actual != crc)
    refuse(fmt::format("CRC-32 {:08x}", actual), fmt::format("its seal records CRC-32 {:08x} (a byte has changed)", crc));
  bytes.resize(payload);
  return bytes;
}

}  // namespace

std::uint32_t StateWriter::checksum() const { return crc32_of(bytes_); }

std::string StateWriter::sealed() const {
  std::string out = bytes_;
  const auto length = static_cast<std::uint64_t>(bytes_.size());
  const std::uint32_t crc = checksum();
  out.append(kSealTag);
  out.append(reinterpret_cast<const char*>(&length), sizeof length);
  out.append(reinterpret_cast<const char*>(&crc), sizeof crc);
  return out;
}

StateReader::StateReader(std::string sealed_bytes, std::string source)
    : bytes_(unsealed(std::move(sealed_bytes), source)), source_(std::move(source)) {}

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
