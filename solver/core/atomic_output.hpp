#pragma once
// Output that is either complete or absent: written to a temporary file beside the
// target and renamed over it only on commit(), so an interrupted or failed write never
// leaves a half-written file under the final name.
#include <filesystem>
#include <string_view>

namespace cfddem::core {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& temporary() const noexcept { return temporary_; }
  const std::filesystem::path& target() const noexcept { return target_; }
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
};

// Throws InputError(field, path, ...) unless `path` can be created: its folder exists
// and is writable, and the path is not a folder. Called before any work is done.
void require_writable_file(const std::filesystem::path& path, std::string_view field);

// Writes `content` to `path` through AtomicOutput.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace cfddem::core
