#include "kiln/io/csv_writer.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace kiln {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, int significant_digits,
                     bool append)
    : out_(path, append), columns_(std::move(columns)), digits_(significant_digits) {
  if (out_.size() > 0) return;
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) header += (i ? "," : "") + columns_[i];
  out_.append(header + '\n');
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument(fmt::format("CSV row has {} values for {} columns", values.size(), columns_.size()));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += fmt::format("{}{:.{}g}", i ? "," : "", values[i], digits_);
  out_.append(line + '\n');
}

}  // namespace kiln
