#include "runs/dem_step_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "kiln/scene/quantities.hpp"

namespace kiln::particles {

long dem_steps_per_window(const SceneFile& scene, double window_s, double dt) {
  if (window_s / dt > quantity::max_windows)  // a count of steps that a long still holds
    scene.table("dem").fail("time_step_s", fmt::format("{:g} s makes {:.3g} DEM steps per window of {:g} s, more than "
                                                       "{:g}; choose a longer step", dt, window_s / dt, window_s,
                                                       quantity::max_windows));
  const long steps = std::max(1L, std::lround(window_s / dt));
  if (std::abs(static_cast<double>(steps) * dt - window_s) > 1e-9 * window_s)
    scene.table("run").fail("window_s", fmt::format("must be a whole number of DEM steps of {} s", dt));
  return steps;
}

void DemStepCheck::operator()() {
  if (checked_ || sys_.size() == 0) return;
  checked_ = true;
  const double dt = sys_.settings().time_step_s;
  const auto report = sys_.time_step_report();
  spdlog::info("{}", report.describe(dt));
  if (report.too_large && !sys_.settings().allow_large_time_step)
    scene_.table("dem").fail("time_step_s", fmt::format("{} exceeds {:.0f}% of the critical step ({:.3e} s); reduce it or set "
                                                        "allow_large_time_step = true",
                                                        dt, 100 * sys_.settings().max_step_fraction, report.limit_s));
  if (const auto* bridges = sys_.cohesion()) check_viscous_step(*bridges, dt);
}

// The lubrication force of a liquid bridge is a damper of c_n = 6 pi mu R_v^2 / H_min: explicit steps
// above 2 m* / c_n amplify it (docs/dem.md, "Viscous forces").
void DemStepCheck::check_viscous_step(const cohesion::CohesionModel& bridges, double dt) const {
  double limit = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sys_.size(); ++i) limit = std::min(limit, bridges.viscous_time_step_s(sys_.radius(i), sys_.mass(i)));
  const double allowed = sys_.settings().max_step_fraction * limit;
  if (dt <= allowed || sys_.settings().allow_large_time_step) return;
  scene_.table("dem").fail("time_step_s", fmt::format("{} exceeds {:.0f}% of the viscous step of the liquid bridges ({:.3e} s, "
                                                      "2 m / (6 pi mu R^2 / H_min)); reduce it, lower [cohesion] "
                                                      "liquid_viscosity_Pa_s or raise min_separation_ratio",
                                                      dt, 100 * sys_.settings().max_step_fraction, limit));
}

}  // namespace kiln::particles
