#pragma once
// The binary state of a run, for checkpoints and restart: named sections of raw values in this
// machine's byte order, written whole and read back bit for bit, so a restarted run continues
// exactly where the checkpoint left it. A section name is checked on reading, so a state written
// by a different build layout or for a different scene fails loudly at the first mismatch instead
// of being read as garbage. The bytes end with a seal (kSealTag, the payload length and the
// payload's CRC-32, zlib's polynomial): a truncated, extended or bit-flipped file is refused before
// any of it is read, so a damaged checkpoint can never be restarted from.
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "solver/core/types.hpp"

namespace cfddem::core {

class StateWriter {
 public:
  void section(std::string_view name) { text(name); }
  void text(std::string_view s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s.data(), s.size());
  }
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void values(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value(static_cast<std::uint64_t>(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  // Eigen's Vec3 is three contiguous doubles but not trivially copyable by the type traits.
  void values(const std::vector<Vec3>& v) {
    value(static_cast<std::uint64_t>(v.size()));
    for (const Vec3& x : v) bytes_.append(reinterpret_cast<const char*>(x.data()), 3 * sizeof(Real));
  }
  // The payload followed by its seal: what a checkpoint file holds.
  std::string sealed() const;
  // The payload's CRC-32, as the seal records it: two states are the same bytes when these agree.
  std::uint32_t checksum() const;

 private:
  std::string bytes_;
};

inline constexpr std::string_view kSealTag = "CFDDEMCK";
inline constexpr std::size_t kSealBytes = kSealTag.size() + sizeof(std::uint64_t) + sizeof(std::uint32_t);

// Every failure (seal missing or not matching, truncated, wrong section, wrong size) throws
// InputError naming `source` (the checkpoint file) as the field, so a damaged checkpoint exits with
// code 2 and one line.
class StateReader {
 public:
  // `sealed_bytes` as StateWriter::sealed() wrote them; the seal is checked here.
  StateReader(std::string sealed_bytes, std::string source);

  void section(std::string_view name);
  std::string text();
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  // Reads a vector; when `expected` is given, its length must be that (the scene's particle or
  // cell count) or the read fails naming `what`.
  template <class T>
  void values(std::vector<T>& out, std::string_view what, long expected = -1) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto n = static_cast<std::size_t>(value<std::uint64_t>());
    if (expected >= 0 && n != static_cast<std::size_t>(expected)) fail_size(what, n, expected);
    if (n > remaining() / sizeof(T)) fail_truncated(what);
    out.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(out.data()), take(n * sizeof(T)), n * sizeof(T));
  }
  void values(std::vector<Vec3>& out, std::string_view what, long expected = -1) {
    const auto n = static_cast<std::size_t>(value<std::uint64_t>());
    if (expected >= 0 && n != static_cast<std::size_t>(expected)) fail_size(what, n, expected);
    if (n > remaining() / (3 * sizeof(Real))) fail_truncated(what);
    out.resize(n);
    for (Vec3& x : out) std::memcpy(x.data(), take(3 * sizeof(Real)), 3 * sizeof(Real));
  }
  bool at_end() const noexcept { return offset_ == bytes_.size(); }
  const std::string& source() const noexcept { return source_; }

 private:
  const char* take(std::size_t n);
  std::size_t remaining() const noexcept { return bytes_.size() - offset_; }
  [[noreturn]] void fail_size(std::string_view what, std::size_t got, long expected) const;
  [[noreturn]] void fail_truncated(std::string_view what) const;

  std::string bytes_;
  std::string source_;
  std::size_t offset_ = 0;
};

}  // namespace cfddem::core
