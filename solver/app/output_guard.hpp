#pragma once
// Bad input found once the run has begun (a bed file, a probe the bed does not have) leaves
// nothing behind: what the run created under --out is removed again, what was there stays.
#include <filesystem>
#include <set>

namespace cfddem::app {

class OutputGuard {
 public:
  // Throws core::InputError("--out", ...) when `out` is empty, a file, or an unreadable folder.
  explicit OutputGuard(const std::filesystem::path& out);
  void undo() const;

 private:
  std::filesystem::path created_;  // the topmost folder of --out that did not exist (removed whole)
  std::filesystem::path folder_;   // --out when it existed, with the entries it held
  std::set<std::filesystem::path> before_;
};

}  // namespace cfddem::app
