#include <fmt/format.h>

#include "reports/document/report.hpp"

namespace cfddem::document {

namespace {

std::string cell(std::string text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

struct BlockMarkdown {
  std::string& out;
  const std::filesystem::path& folder;
  void operator()(const Paragraph& p) const { out += p.text + "\n\n"; }
  void operator()(const Table& t) const {
    if (!t.caption.empty()) out += "*" + t.caption + "*\n\n";
    out += "|";
    for (const auto& h : t.header) out += " " + cell(h) + " |";
    out += "\n|";
    for (std::size_t i = 0; i < t.header.size(); ++i) out += i == 0 ? "---|" : "---:|";
    out += "\n";
    for (const auto& row : t.rows) {
      out += "|";
      for (const auto& c : row) out += " " + cell(c) + " |";
      out += "\n";
    }
    out += "\n";
  }
  void operator()(const Figure& f) const {
    out += fmt::format("![{}]({})\n\n*{}*\n\n", cell(f.caption), f.png.lexically_relative(folder).generic_string(),
                       f.caption);
  }
};

}  // namespace

std::string to_markdown(const Report& report, const std::filesystem::path& markdown_folder) {
  std::string out = "# " + report.title + "\n\n";
  for (const auto& [k, v] : report.facts) out += "- **" + k + "**: " + v + "\n";
  out += "\n";
  for (const auto& s : report.sections) {
    out += "## " + s.title + "\n\n";
    for (const auto& b : s.blocks) std::visit(BlockMarkdown{out, markdown_folder}, b);
  }
  return out;
}

}  // namespace cfddem::document
