#pragma once
// [run]: the time frame of a run, shared by all run modes.
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles {

struct RunSettings {
  double end_time_s = 0;
  double window_s = 0;           // coupling window: the gas is held fixed over it
  double output_interval_s = 0;  // a multiple of window_s (rounded to whole windows)

  static RunSettings from_scene(const SceneFile& scene);
  [[nodiscard]] long windows() const;
  [[nodiscard]] long windows_per_output() const;
};

}  // namespace kiln::particles
