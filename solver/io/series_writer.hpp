#pragma once
// The probe time series of a run (`series.csv`): a header of named columns, then one row
// per recorded step, flushed as it goes so a running case can be watched (tail, plots).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace cfddem::io {

class SeriesWriter {
 public:
  // Throws std::runtime_error when the file cannot be created.
  SeriesWriter(const std::filesystem::path& path, std::vector<std::string> columns);

  const std::vector<std::string>& columns() const noexcept { return columns_; }
  // One value per column, written with 17 significant digits (round-trips exactly).
  void append(const std::vector<double>& row);
  void flush();

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

}  // namespace cfddem::io
