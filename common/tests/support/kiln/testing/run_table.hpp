#pragma once
// The [run] table of a test scene (read by both processes): mode, end time and window [s], and any
// further keys. Part of kiln_test_support.
#include <fmt/format.h>
#include <string>

namespace kiln::testing {

inline std::string run_table(const std::string& mode, double end_time_s, double window_s, const std::string& extra = "") {
  return fmt::format("[run]\nmode = \"{}\"\nend_time_s = {}\nwindow_s = {}\n{}", mode, end_time_s, window_s, extra);
}

}  // namespace kiln::testing
