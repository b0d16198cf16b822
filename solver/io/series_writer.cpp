#include "solver/io/series_writer.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "solver/core/csv.hpp"

namespace cfddem::io {

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)), out_(path) {
  if (!out_) throw std::runtime_error(fmt::format("cannot create {}", path.string()));
  std::string header;
  for (const auto& c : columns_) header += (header.empty() ? "" : ",") + core::csv_field(c);
  out_ << header << '\n';
}

void SeriesWriter::append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument(fmt::format("SeriesWriter: {} values for {} columns", row.size(), columns_.size()));
  }
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) line += fmt::format(i == 0 ? "{:.17g}" : ",{:.17g}", row[i]);
  out_ << line << '\n';
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}", path_.string()));
}

void SeriesWriter::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}", path_.string()));
}

}  // namespace cfddem::io
