#include "kiln/io/output_error.hpp"

#include <cerrno>
#include <cinttypes>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>

namespace kiln {

std::string describe_write_failure(const std::filesystem::path& path, int error_number, std::string_view detail) {
  std::string text;
  if (error_number == ENOSPC)
    text = fmt::format("disk full at {}", path.string());
  else if (error_number == EDQUOT)
    text = fmt::format("disk quota exceeded at {}", path.string());
  else
    text = fmt::format("cannot write {}: {}", path.string(), std::strerror(error_number));
  if (!detail.empty()) text += fmt::format(" ({})", detail);
  return text;
}

OutputError write_failed(const std::filesystem::path& path, int error_number, std::string_view detail) {
  return OutputError(describe_write_failure(path, error_number, detail), error_number);
}

int injected_write_error(std::uintmax_t size_after) noexcept {
  const char* v = std::getenv("KILN_TEST_FILE_SIZE_LIMIT");  // read at every write: cheap beside the write
  const std::uintmax_t limit = v != nullptr && *v != '\0' ? std::strtoumax(v, nullptr, 10) : 0;
  return limit > 0 && size_after > limit ? ENOSPC : 0;
}

}  // namespace kiln
