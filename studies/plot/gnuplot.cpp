#include "studies/plot/gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "solver/core/atomic_output.hpp"

extern char** environ;

namespace cfddem::plot {

namespace fs = std::filesystem;

namespace {

// Runs `program file` without a shell and returns its exit status.
int run(const std::string& program, const fs::path& file) {
  std::vector<std::string> args{program, file.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) return 127;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return 127;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace

std::string gnuplot_program() {
  const char* env = std::getenv("CFDDEM_GNUPLOT");
  return env != nullptr && *env != '\0' ? env : CFDDEM_GNUPLOT;
}

std::string gnuplot_string(std::string_view text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

void render_png(std::string_view script, const fs::path& png, PngSize size) {
  core::AtomicOutput out(png);
  const fs::path script_path = out.temporary().string() + ".gp";
  {
    std::ofstream file(script_path);
    file << fmt::format("set terminal pngcairo enhanced size {},{} font 'DejaVu Sans,11'\n", size.width,
                        size.height)
         << "set output " << gnuplot_string(out.temporary().string()) << "\n"
         << script << "\nunset output\n";
    if (!file) throw std::runtime_error(fmt::format("cannot write the gnuplot script {}", script_path.string()));
  }
  const std::string program = gnuplot_program();
  const int status = run(program, script_path);
  std::error_code ignored;
  fs::remove(script_path, ignored);
  if (status == 127) throw std::runtime_error(fmt::format("cannot run gnuplot ('{}'): install gnuplot-nox", program));
  if (status != 0) throw std::runtime_error(fmt::format("gnuplot failed (exit {}) drawing {}", status, png.string()));
  if (!fs::exists(out.temporary())) throw std::runtime_error(fmt::format("gnuplot wrote no {}", png.string()));
  out.commit();
}

}  // namespace cfddem::plot
