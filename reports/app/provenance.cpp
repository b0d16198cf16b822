#include "reports/app/provenance.hpp"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <thread>

#include <fmt/format.h>

namespace cfddem::report_app {

namespace {

std::string command_output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

}  // namespace

std::string source_commit() {
  const std::string git = fmt::format("git -C '{}' ", CFDDEM_SOURCE_DIR);
  const std::string commit = command_output(git + "rev-parse --short HEAD 2>/dev/null");
  if (commit.empty()) return "unknown";
  const bool dirty = !command_output(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  return fmt::format("{} ({})", commit, dirty ? "uncommitted changes" : "clean");
}

std::string machine_description() {
  std::array<char, 256> host{};
  ::gethostname(host.data(), host.size() - 1);
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  const double gib = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE)) /
                     (1024.0 * 1024.0 * 1024.0);
  return fmt::format("{}: {}, {} cores, {:.0f} GiB", host.data(), cpu, std::thread::hardware_concurrency(), gib);
}

}  // namespace cfddem::report_app
