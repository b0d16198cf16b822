#include "solver/app/output_guard.hpp"

#include "solver/core/input_error.hpp"

namespace cfddem::app {

namespace fs = std::filesystem;

OutputGuard::OutputGuard(const fs::path& out) {
  std::error_code ec;
  if (out.empty()) throw core::InputError("--out", "", "must name a folder");
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw core::InputError("--out", out.string(), "must be a folder (it is a file)");
  fs::path created = fs::absolute(out).lexically_normal();
  while (!created.parent_path().empty() && created.parent_path() != created && !fs::exists(created.parent_path(), ec)) {
    created = created.parent_path();
  }
  if (!fs::exists(created, ec)) {
    created_ = created;
    return;
  }
  folder_ = out;
  for (const auto& e : fs::directory_iterator(out, ec)) before_.insert(e.path().filename());
  if (ec) throw core::InputError("--out", out.string(), "must be a readable folder (" + ec.message() + ")");
}

void OutputGuard::undo() const {
  std::error_code ec;
  if (!created_.empty()) {
    fs::remove_all(created_, ec);
    return;
  }
  for (const auto& e : fs::directory_iterator(folder_, ec)) {
    if (before_.count(e.path().filename()) == 0) fs::remove_all(e.path(), ec);
  }
}

}  // namespace cfddem::app
