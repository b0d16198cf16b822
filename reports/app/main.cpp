// cfddem-report: the validation report of campaign results, one self-contained HTML file
// and its Markdown twin (README "cfddem-report"). Reads result files only.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "reports/app/report_builder.hpp"
#include "solver/core/atomic_output.hpp"
#include "solver/core/input_error.hpp"
#include "solver/core/program.hpp"

namespace fs = std::filesystem;
using cfddem::core::InputError;

namespace {

struct Args {
  std::string dir, out, markdown, thresholds, profile;
  bool json = false;
};

// FILE.html -> FILE.md, FILE_figures/, FILE_thresholds.json beside it.
fs::path beside(const fs::path& out, const std::string& suffix) {
  return out.parent_path() / (out.stem().string() + suffix);
}

void replace_folder(const fs::path& staging, const fs::path& target) {
  std::error_code ec;
  fs::remove_all(target, ec);
  fs::rename(staging, target);
}

int build(Args a) {
  const fs::path out = a.out;
  if (out.extension() != ".html") throw InputError("--out", a.out, "must name an .html file");
  const fs::path md = a.markdown.empty() ? beside(out, ".md") : fs::path(a.markdown);
  const fs::path thresholds = a.thresholds.empty() ? beside(out, "_thresholds.json") : fs::path(a.thresholds);
  for (const auto& [file, field] : {std::pair{out, "--out"}, std::pair{md, "--markdown"}, std::pair{thresholds, "--thresholds"}}) {
    cfddem::core::require_writable_file(file, field);
  }
  const fs::path figures = beside(out, "_figures");
  const fs::path staging = beside(out, fmt::format("_figures.partial.{}", ::getpid()));
  fs::create_directories(staging);
  try {
    auto built = cfddem::report_app::build_report(a.dir, a.profile, staging);
    // Figures are referenced where they will live once the folder is in place.
    for (auto& section : built.report.sections) {
      for (auto& block : section.blocks) {
        if (auto* f = std::get_if<cfddem::document::Figure>(&block)) f->png = fs::absolute(figures / f->png.filename());
      }
    }
    const std::string markdown = cfddem::document::to_markdown(built.report, fs::absolute(md).parent_path());
    for (auto& section : built.report.sections) {
      for (auto& block : section.blocks) {
        if (auto* f = std::get_if<cfddem::document::Figure>(&block)) f->png = staging / f->png.filename();
      }
    }
    const std::string html = cfddem::document::to_html(built.report);
    replace_folder(staging, figures);
    cfddem::core::write_file_atomically(md, markdown);
    cfddem::core::write_file_atomically(thresholds, built.thresholds.at("thresholds").dump(2) + "\n");
    cfddem::core::write_file_atomically(out, html);
    built.summary["files"] = {{"html", out.string()}, {"markdown", md.string()}, {"figures", figures.string()},
                              {"thresholds", thresholds.string()}};
    if (a.json) {
      std::cout << built.summary.dump(2) << "\n";
    } else {
      std::cout << fmt::format("report: {} (Markdown {}, figures {}, measured thresholds {})\n", out.string(),
                               md.string(), figures.string(), thresholds.string());
    }
  } catch (...) {
    std::error_code ec;
    fs::remove_all(staging, ec);
    throw;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"cfddem-report: the validation report (HTML and Markdown) of cfddem-study results"};
  Args a;
  app.add_option("DIR", a.dir, "a campaign results folder, or a folder of them")->required();
  app.add_option("--out", a.out, "the HTML file to write (FILE.md, FILE_figures/ and FILE_thresholds.json go beside it)")
      ->required();
  app.add_option("--markdown", a.markdown, "the Markdown twin (default: FILE.md)");
  app.add_option("--thresholds", a.thresholds,
                 "measured criteria for cfddem-advise --thresholds (default: FILE_thresholds.json)");
  app.add_option("--profile", a.profile, "only this profile of each campaign (default: every profile run)");
  app.add_flag("--json", a.json, "print the critical ratios and files as JSON");
  int code = 0;
  const int parsed = cfddem::core::run_program("cfddem-report", app, argc, argv, [&] { code = build(a); });
  return parsed != 0 ? parsed : code;
}
