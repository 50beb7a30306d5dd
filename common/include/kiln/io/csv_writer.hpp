#pragma once
// A CSV table written row by row, each row on disk when write_row returns, so a run that stops early
// still leaves every completed row. Every write is checked: a row that does not fit (disk full) throws
// OutputError and is not left half-written.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "kiln/io/text_file.hpp"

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
  TextFile out_;
  std::vector<std::string> columns_;
  int digits_ = 10;
};

}  // namespace kiln
