#include "runs/run_settings.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "kiln/scene/quantities.hpp"

namespace kiln::particles {

RunSettings RunSettings::from_scene(const SceneFile& scene) {
  const auto run = scene.table("run");
  // The fluid's tables mean nothing without a fluid: a scene that has them but runs none is refused.
  if (const std::string mode = run.string("mode"); mode != "coupled")
    for (const char* table : {"fluid", "coupling"})
      if (scene.has(table))
        scene.root().fail(table, fmt::format("[{}] belongs to coupled runs, but [run] mode = \"{}\" runs no fluid: remove "
                                             "it, or set mode = \"coupled\"", table, mode));
  RunSettings s;
  s.end_time_s = run.number("end_time_s", quantity::duration_s);
  s.window_s = run.number("window_s", Range::left_open(0.0, s.end_time_s));
  s.output_interval_s = run.number_or("output_interval_s", s.window_s, Range::closed(s.window_s, quantity::duration_s.hi));
  if (s.end_time_s / s.window_s > quantity::max_windows)
    run.fail("window_s", fmt::format("{:g} s makes {:.3g} windows of the end time {:g} s, more than {:g}; choose a "
                                     "longer window", s.window_s, s.end_time_s / s.window_s, s.end_time_s,
                                     quantity::max_windows));
  return s;
}

long RunSettings::windows() const { return static_cast<long>(std::ceil(end_time_s / window_s - 1e-9)); }

long RunSettings::windows_per_output() const {
  return std::max(1L, static_cast<long>(std::llround(output_interval_s / window_s)));
}

}  // namespace kiln::particles
