#include "solver/io/series_writer.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "solver/core/csv.hpp"

namespace cfddem::io {

namespace {
std::string header_of(const std::vector<std::string>& columns) {
  std::string header;
  for (const auto& c : columns) header += (header.empty() ? "" : ",") + core::csv_field(c);
  return header;
}
}  // namespace

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)), out_(path) {
  if (!out_) throw std::runtime_error(fmt::format("cannot create {}", path.string()));
  const std::string header = header_of(columns_) + '\n';
  out_ << header;
  bytes_ = header.size();
}

SeriesWriter::SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns, std::uintmax_t bytes)
    : path_(path), columns_(std::move(columns)) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size < bytes)
    throw std::runtime_error(fmt::format("cannot restart {}: it has {} bytes, the checkpoint needs its first {}",
                                         path.string(), error ? 0 : size, bytes));
  std::string first_line;
  std::ifstream in(path);
  std::getline(in, first_line);
  if (first_line != header_of(columns_))
    throw std::runtime_error(fmt::format("cannot restart {}: its header is not this scene's columns", path.string()));
  std::filesystem::resize_file(path, bytes);
  bytes_ = bytes;
  out_.open(path, std::ios::app);
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

std::uintmax_t SeriesWriter::bytes_written() {
  flush();
  return bytes_;
}

void SeriesWriter::append(const std::vector<double>& row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument(fmt::format("SeriesWriter: {} values for {} columns", row.size(), columns_.size()));
  }
  std::string line;
  for (std::size_t i = 0; i < row.size(); ++i) line += fmt::format(i == 0 ? "{:.17g}" : ",{:.17g}", row[i]);
  line += '\n';
  // Row by row to the file (one write each): a run killed at any moment leaves whole rows only,
  // and a watcher never reads half a row.
  out_ << line << std::flush;
  bytes_ += line.size();
  if (!out_) throw std::runtime_error(fmt::format("cannot write {} ({})", path_.string(), std::strerror(errno)));
}

void SeriesWriter::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}", path_.string()));
}

}  // namespace cfddem::io
