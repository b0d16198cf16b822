#pragma once
// A report as a document: a header of facts (profile, durations, commit, machine) and
// sections of paragraphs, tables and figures, written as one HTML file or as Markdown.
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace cfddem::document {

struct Paragraph {
  std::string text;  // plain text; `code` spans in backquotes
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string caption;
};

struct Figure {
  std::filesystem::path png;  // an existing PNG file
  std::string caption;
};

using Block = std::variant<Paragraph, Table, Figure>;

struct Section {
  std::string title;
  std::vector<Block> blocks;
  Section& paragraph(std::string text) { return blocks.emplace_back(Paragraph{std::move(text)}), *this; }
  Section& table(Table t) { return blocks.emplace_back(std::move(t)), *this; }
  Section& figure(std::filesystem::path png, std::string caption) {
    return blocks.emplace_back(Figure{std::move(png), std::move(caption)}), *this;
  }
};

struct Report {
  std::string title;
  std::vector<std::pair<std::string, std::string>> facts;  // shown under the title
  std::vector<Section> sections;
};

// One self-contained HTML file: figures embedded as data: URIs.
std::string to_html(const Report& report);

// Markdown; figures are linked relative to `markdown_folder` (where the .md file goes).
std::string to_markdown(const Report& report, const std::filesystem::path& markdown_folder);

}  // namespace cfddem::document
