#pragma once
// One cfddem-study at a time per results folder: an exclusive flock on DIR/.lock, held for
// the life of the object and released by the kernel if the process dies.
#include <filesystem>

namespace cfddem::campaign {

class CampaignLock {
 public:
  // Throws core::InputError("--out", DIR, ...) when another process holds the folder.
  explicit CampaignLock(const std::filesystem::path& folder);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace cfddem::campaign
