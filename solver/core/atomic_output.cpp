#include "solver/core/atomic_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

#include "solver/core/input_error.hpp"

namespace cfddem::core {

namespace fs = std::filesystem;

namespace {
fs::path temporary_beside(const fs::path& target) {
  std::random_device rd;
  const auto tag = fmt::format(".{}.{}.{:08x}.tmp", target.filename().string(), ::getpid(), rd());
  return target.parent_path() / tag;
}
}  // namespace

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)), temporary_(temporary_beside(target_)) {}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove(temporary_, ignored);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot write {}: {}", target_.string(), ec.message()));
  committed_ = true;
}

void require_writable_file(const fs::path& path, std::string_view field) {
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (path.empty()) throw InputError(std::string(field), "", "must name a file");
  if (fs::is_directory(path, ec)) throw InputError(std::string(field), path.string(), "is a folder, not a file");
  if (!fs::is_directory(folder, ec)) {
    throw InputError(std::string(field), path.string(), "is in a folder that does not exist");
  }
  if (::access(folder.c_str(), W_OK) != 0) {
    throw InputError(std::string(field), path.string(), "is in a folder that is not writable");
  }
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  AtomicOutput out(path);
  {
    std::ofstream file(out.temporary(), std::ios::binary);
    file.write(content.data(), static_cast<std::streamsize>(content.size()));
    file.close();
    // errno still holds why the stream failed (no space left, quota, I/O error).
    if (!file) throw std::runtime_error(fmt::format("cannot write {} ({})", path.string(), std::strerror(errno)));
  }
  out.commit();
}

}  // namespace cfddem::core
