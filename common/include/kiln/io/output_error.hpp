#pragma once
// The one error type for an output folder that cannot be used: another run holds it, or a write
// into it failed (disk full, read-only, quota, I/O error). Both processes stop on it with
// output_error_exit_status and one line naming the file, e.g. "disk full at runs/x/fields.h5".
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace kiln {

class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message, int error_number = 0)
      : std::runtime_error(message), error_number_(error_number) {}
  /// errno of the failed write (0: not a failed write, e.g. a folder in use).
  [[nodiscard]] int error_number() const noexcept { return error_number_; }

 private:
  int error_number_;
};

/// Exit status of a process that stopped on an OutputError (docs/coupling.md, "Exit statuses").
inline constexpr int output_error_exit_status = 4;

/// "disk full at PATH" for ENOSPC (and "disk quota exceeded at PATH" for EDQUOT), else
/// "cannot write PATH: <strerror>"; `detail` (if any) follows in parentheses.
[[nodiscard]] std::string describe_write_failure(const std::filesystem::path& path, int error_number,
                                                 std::string_view detail = "");
[[nodiscard]] OutputError write_failed(const std::filesystem::path& path, int error_number,
                                       std::string_view detail = "");

/// Test switch: with KILN_TEST_FILE_SIZE_LIMIT=N in the environment, a checked write that would let an
/// output file grow past N bytes fails with ENOSPC, as on a full disk (for machines where a test cannot
/// mount a small tmpfs). Returns ENOSPC when `size_after` exceeds the limit, else 0.
[[nodiscard]] int injected_write_error(std::uintmax_t size_after) noexcept;

}  // namespace kiln
