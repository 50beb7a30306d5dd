#include "kiln/io/restart_io.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

#include "kiln/scene/quantities.hpp"

namespace kiln::restart {

void write_arrays(const h5::Group& g, const Arrays& arrays) {
  std::string keys;
  for (const auto& [k, v] : arrays) {
    keys += (keys.empty() ? "" : "\n") + k;
    if (!v.empty()) g.write(k, v, {v.size()});
  }
  g.set_attribute("keys", std::string_view{keys});
}

Arrays read_arrays(const h5::Group& g) {
  Arrays out;
  const std::string keys = g.string_attribute("keys");
  std::size_t a = 0;
  while (a < keys.size()) {
    const auto b = std::min(keys.find('\n', a), keys.size());
    const std::string k = keys.substr(a, b - a);
    out[k] = g.has(k) ? g.read_doubles(k) : std::vector<double>{};
    a = b + 1;
  }
  return out;
}

const std::vector<double>& take(const Arrays& a, const std::string& name, std::size_t size) {
  const auto it = a.find(name);
  if (it == a.end()) throw std::runtime_error(fmt::format("restart file: no record '{}'", name));
  if (it->second.size() != size)
    throw std::runtime_error(fmt::format("restart file: '{}' holds {} values, expected {} (was it written for "
                                         "another scene?)", name, it->second.size(), size));
  return it->second;
}

long windows_per_restart(const Params& run, double window_s) {
  const double interval = run.number_or("restart_interval_s", 0.0, quantity::time_s);
  return interval > 0 ? std::max(1L, std::lround(interval / window_s)) : 0;
}

void write_file(const std::filesystem::path& file, std::string_view format, const WindowPoint& at,
                const std::function<void(const h5::Group& root)>& fill) {
  h5::write_file_whole(file, [&](const h5::Group& root) {
    root.set_attribute("format", format);
    root.set_attribute("window", at.window);
    root.set_attribute("time_s", at.time_s);
    fill(root);
  });
}

h5::File open_file(const std::filesystem::path& file, std::string_view format, WindowPoint& at) {
  if (!std::filesystem::exists(file)) throw std::runtime_error(fmt::format("no restart file {}", file.string()));
  auto f = h5::File::open_read(file);
  const auto& root = f.root();
  if (root.string_attribute("format") != format)
    throw std::runtime_error(fmt::format("{} is a '{}' file, not a '{}' file", file.string(),
                                         root.string_attribute("format"), format));
  at.window = root.int_attribute("window");
  at.time_s = root.double_attribute("time_s");
  return f;
}

}  // namespace kiln::restart
