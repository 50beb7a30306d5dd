#pragma once
// What the restart files of both processes share (particles_restart.h5, fluid_restart.h5, the DEM's
// restart.h5): named double arrays in a group, the window a coupled run continues from, and writing
// through a temporary file so that a crash never leaves half a restart behind.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "kiln/io/hdf5.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::restart {

using Arrays = std::map<std::string, std::vector<double>>;

/// One dataset per array (empty ones are left out and read back as empty) and their names in the
/// group's "keys" attribute.
void write_arrays(const h5::Group& g, const Arrays& arrays);
[[nodiscard]] Arrays read_arrays(const h5::Group& g);
/// The array `name` of `a`, checked to hold `size` values (throws naming the file's record).
[[nodiscard]] const std::vector<double>& take(const Arrays& a, const std::string& name, std::size_t size);

/// The window boundary a coupled run stopped at: the index of the next window and its start time.
struct WindowPoint {
  std::int64_t window = 0;
  double time_s = 0;
};

/// [run] restart_interval_s of a coupled run in whole windows of `window_s` (0: restart files only
/// when the run stops). Both processes read it, so that they write at the same windows.
[[nodiscard]] long windows_per_restart(const Params& run, double window_s);

/// Creates `file` (through file + ".tmp" and a rename) with root attributes format, window and
/// time_s; `fill` writes the rest.
void write_file(const std::filesystem::path& file, std::string_view format, const WindowPoint& at,
                const std::function<void(const h5::Group& root)>& fill);
/// Opens `file` for reading, checks its format and returns where it continues from.
[[nodiscard]] h5::File open_file(const std::filesystem::path& file, std::string_view format, WindowPoint& at);

}  // namespace kiln::restart
