#pragma once
// Drives a ThermalCore through windows of uniform gas (what the prescribed-gas mode does).
#include <functional>
#include <vector>

#include "kiln/properties/humid_air.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles::testing {

inline GasSample dry_air(double T, double slip, double rh = 0.0) {
  GasSample g;
  g.temperature_K = T;
  g.slip_speed_m_per_s = slip;
  g.vapour_mass_fraction = humid_air::vapour_mass_fraction_at(T, g.pressure_Pa, rh);
  return g;
}

/// Runs [t, t + duration) in windows of `window` s; calls `each(t_end)` after every window.
inline void run_windows(ThermalCore& core, const GasSample& gas, double duration, double window,
                        const std::function<void(double)>& each = {}, double t0 = 0.0) {
  std::vector<GasSample> samples(core.size(), gas);
  for (double t = t0; t < t0 + duration - 1e-12; t += window) {
    const double dt = std::min(window, t0 + duration - t);
    core.advance(t, dt, samples, {});
    if (each) each(t + dt);
  }
}

}  // namespace kiln::particles::testing
