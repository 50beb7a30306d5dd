#include "dem/dem_settings.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "kiln/scene/quantities.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::particles::dem {

DemSettings DemSettings::from_scene(const Params& p) {
  DemSettings s;
  s.time_step_s = p.number("time_step_s", Range::positive());
  const auto g = p.numbers_or("gravity_m_per_s2", {0, 0, -9.81}, Range::any(), 3);
  s.gravity = {g[0], g[1], g[2]};
  s.skin_m = p.number_or("neighbour_skin_m", 0.0, Range::closed(0.0, quantity::length_m.hi));
  s.max_step_fraction = p.number_or("max_step_fraction", 0.2, Range::left_open(0, 1));
  s.allow_large_time_step = p.boolean_or("allow_large_time_step", false);
  s.impact_speed_m_per_s = p.number_or("impact_speed_m_per_s", 1.0, Range::positive());
  if (p.has("periodic")) {
    // periodic = "y" or "xy": the listed directions wrap inside [domain_min_m, domain_max_m].
    const std::string axes = p.string("periodic");
    for (char c : axes) {
      if (c < 'x' || c > 'z') p.fail("periodic", "expected a subset of \"xyz\", e.g. \"y\"");
      s.domain.periodic[static_cast<std::size_t>(c - 'x')] = true;
    }
    const auto lo = read_point(p, "domain_min_m");
    const auto hi = read_point(p, "domain_max_m");
    s.domain.lo = {lo[0], lo[1], lo[2]};
    s.domain.hi = {hi[0], hi[1], hi[2]};
    for (int d = 0; d < 3; ++d)
      if (s.domain.periodic[static_cast<std::size_t>(d)] && !(hi[static_cast<std::size_t>(d)] > lo[static_cast<std::size_t>(d)]))
        p.fail("domain_max_m", "must exceed domain_min_m along every periodic direction");
  }
  return s;
}

std::string TimeStepReport::describe(double dt) const {
  return fmt::format("time step {:.3e} s: Rayleigh step {:.3e} s, contact duration {:.3e} s; "
                     "dt is {:.1f}% of the smaller (limit {:.0f}%)",
                     dt, scales.rayleigh_s, scales.contact_s,
                     100.0 * dt / std::fmin(scales.rayleigh_s, scales.contact_s),
                     100.0 * limit_s / std::fmin(scales.rayleigh_s, scales.contact_s));
}

TimeStepReport check_time_step(const DemSettings& s, const contact::ContactModel& model, double min_radius_m,
                               double min_mass_kg) {
  TimeStepReport r;
  r.scales = model.time_scales(min_radius_m, min_mass_kg, s.impact_speed_m_per_s);
  const double critical = std::fmin(r.scales.rayleigh_s, r.scales.contact_s);  // fmin skips a NaN
  r.limit_s = s.max_step_fraction * critical;
  r.too_large = s.time_step_s > r.limit_s;
  return r;
}

}  // namespace kiln::particles::dem
