#include "studies/campaign/campaign_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "solver/core/input_error.hpp"

namespace cfddem::campaign {

CampaignLock::CampaignLock(const std::filesystem::path& folder) {
  const auto path = folder / ".lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw core::InputError("--out", folder.string(), "is not writable");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw core::InputError("--out", folder.string(), "is in use by another cfddem-study");
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace cfddem::campaign
