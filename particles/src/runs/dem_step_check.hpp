#pragma once
// The [dem] time-step check of DEM runs, made once against the smallest particle present; a run
// whose particles all come from inlets is checked when the first ones arrive.
#include "dem/dem_system.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles {

/// DEM steps of `dt` in a window of `window_s`; SceneError at [run] window_s unless it is a whole number.
long dem_steps_per_window(const SceneFile& scene, double window_s, double dt);

class DemStepCheck {
 public:
  DemStepCheck(const SceneFile& scene, const dem::DemSystem& system) : scene_(scene), sys_(system) {}
  /// Throws SceneError at [dem] time_step_s when the step is too large (unless allowed).
  void operator()();

 private:
  void check_viscous_step(const cohesion::CohesionModel& bridges, double dt) const;
  const SceneFile& scene_;
  const dem::DemSystem& sys_;
  bool checked_ = false;
};

}  // namespace kiln::particles
