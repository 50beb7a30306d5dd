#pragma once
// A CSV table written row by row and flushed after each row, so a run that stops early still
// leaves every completed row on disk.
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace kiln {

class CsvWriter {
 public:
  /// `significant_digits` per value (10 by default; 17 keeps every bit of a double, for books).
  /// `append`: a continued run adds its rows to the file (the header is written only if it is empty).
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, int significant_digits = 10,
            bool append = false);
  void write_row(std::span<const double> values);
  [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return columns_; }

 private:
  std::ofstream out_;
  std::vector<std::string> columns_;
  int digits_ = 10;
};

}  // namespace kiln
