#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "reports/document/base64.hpp"
#include "reports/document/report.hpp"

namespace cfddem::document {

namespace {

std::string escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// Backquoted spans become <code>.
std::string inline_text(std::string_view text) {
  std::string out;
  bool code = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    if (i < text.size() && text[i] != '`') continue;
    out += escape(text.substr(start, i - start));
    if (i < text.size()) out += (code = !code) ? "<code>" : "</code>";
    start = i + 1;
  }
  return code ? out + "</code>" : out;
}

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read figure " + file.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Numbers (1.5, -3e-05, 24 %) are right-aligned in tables, text left-aligned.
bool numeric(const std::string& cell) {
  static const std::regex pattern(R"(^[-+]?[0-9.]+(e[-+]?[0-9]+)?( %)?$)");
  return std::regex_match(cell, pattern);
}

struct BlockHtml {
  std::string& out;
  void operator()(const Paragraph& p) const { out += "<p>" + inline_text(p.text) + "</p>\n"; }
  void operator()(const Table& t) const {
    out += "<table>\n";
    if (!t.caption.empty()) out += "<caption>" + inline_text(t.caption) + "</caption>\n";
    out += "<tr>";
    for (const auto& h : t.header) out += "<th>" + inline_text(h) + "</th>";
    out += "</tr>\n";
    for (const auto& row : t.rows) {
      out += "<tr>";
      for (const auto& cell : row) out += (numeric(cell) ? "<td class=\"n\">" : "<td>") + inline_text(cell) + "</td>";
      out += "</tr>\n";
    }
    out += "</table>\n";
  }
  void operator()(const Figure& f) const {
    out += fmt::format("<figure><img alt=\"{}\" src=\"data:image/png;base64,{}\"><figcaption>{}</figcaption></figure>\n",
                       escape(f.caption), base64(slurp(f.png)), inline_text(f.caption));
  }
};

constexpr const char* kStyle = R"(body{font-family:sans-serif;max-width:1150px;margin:2em auto;color:#222;line-height:1.45}
h1{border-bottom:2px solid #444}h2{border-bottom:1px solid #bbb;margin-top:2em}
table{border-collapse:collapse;margin:1em 0;font-size:0.92em}td,th{border:1px solid #bbb;padding:3px 8px;text-align:left}
th{background:#eee}td.n{text-align:right}caption{caption-side:top;text-align:left;font-style:italic;padding:4px 0}
figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}figcaption{font-style:italic;font-size:0.92em}
code{background:#f4f4f4;padding:0 3px}dl.facts{display:grid;grid-template-columns:max-content auto;gap:2px 1em}dt{font-weight:bold})";

}  // namespace

std::string to_html(const Report& report) {
  std::string out = fmt::format("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{}</title>\n<style>{}</style></head>\n<body>\n<h1>{}</h1>\n<dl class=\"facts\">\n",
                                escape(report.title), kStyle, escape(report.title));
  for (const auto& [k, v] : report.facts) out += "<dt>" + escape(k) + "</dt><dd>" + inline_text(v) + "</dd>\n";
  out += "</dl>\n";
  for (const auto& s : report.sections) {
    out += "<h2>" + escape(s.title) + "</h2>\n";
    for (const auto& b : s.blocks) std::visit(BlockHtml{out}, b);
  }
  return out + "</body></html>\n";
}

}  // namespace cfddem::document
