#pragma once
// The probe time series of a run (`series.csv`): a header of named columns, then one row
// per recorded step, each flushed whole as it is written, so a running case can be watched
// (tail, plots) and a killed one holds whole rows only.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cfddem::io {

class SeriesWriter {
 public:
  // Throws std::runtime_error when the file cannot be created.
  SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns);
  // A restart: continues the file of an earlier run after its first `bytes` (the size it had at
  // the checkpoint; the rows written after it are dropped). Throws std::runtime_error when the
  // file is missing, shorter than that or has another header.
  SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns, std::uintmax_t bytes);

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  // One value per column, written with 17 significant digits (round-trips exactly).
  void append(const std::vector<double>& row);
  void flush();
  // The file's length after a flush(): where a restart from this moment continues.
  std::uintmax_t bytes_written();

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
  std::uintmax_t bytes_ = 0;  // written so far, header included
};

}  // namespace cfddem::io
