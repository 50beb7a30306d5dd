#include "kiln/io/csv_writer.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace kiln {

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, int significant_digits,
                     bool append)
    : columns_(std::move(columns)), digits_(significant_digits) {
  const bool header = !append || !std::filesystem::exists(path) || std::filesystem::file_size(path) == 0;
  out_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!out_) throw std::runtime_error(fmt::format("cannot write '{}'", path.string()));
  if (!header) return;
  for (std::size_t i = 0; i < columns_.size(); ++i) out_ << (i ? "," : "") << columns_[i];
  out_ << '\n' << std::flush;
}

void CsvWriter::write_row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument(fmt::format("CSV row has {} values for {} columns", values.size(), columns_.size()));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += fmt::format("{}{:.{}g}", i ? "," : "", values[i], digits_);
  out_ << line << '\n' << std::flush;
}

}  // namespace kiln
