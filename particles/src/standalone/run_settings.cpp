#include "standalone/run_settings.hpp"

#include <algorithm>
#include <cmath>

namespace kiln::particles {

RunSettings RunSettings::from_scene(const SceneFile& scene) {
  const auto run = scene.table("run");
  (void)run.has("mode");  // read by the executable to pick the run mode
  RunSettings s;
  s.end_time_s = run.number("end_time_s", Range::positive());
  s.window_s = run.number("window_s", Range::left_open(0.0, s.end_time_s));
  s.output_interval_s = run.number_or("output_interval_s", s.window_s, Range::at_least(s.window_s));
  if (s.windows() > 2'000'000'000L) run.fail("window_s", "makes more than 2e9 windows; choose a longer window");
  return s;
}

long RunSettings::windows() const { return static_cast<long>(std::ceil(end_time_s / window_s - 1e-9)); }

long RunSettings::windows_per_output() const {
  return std::max(1L, static_cast<long>(std::llround(output_interval_s / window_s)));
}

}  // namespace kiln::particles
