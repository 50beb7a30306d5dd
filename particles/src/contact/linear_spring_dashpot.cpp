#include "contact/linear_spring_dashpot.hpp"

namespace kiln::particles::contact {

LinearSpringDashpot::LinearSpringDashpot(const Params& p) {
  const double kn = p.number("normal_stiffness_N_per_m", Range::positive());
  const double ratio = p.number_or("tangential_stiffness_ratio", 2.0 / 7.0, Range::non_negative());
  const double kw = p.number_or("wall_normal_stiffness_N_per_m", kn, Range::positive());
  const auto [e, e_wall] = read_restitution(p);
  e_ = e;
  friction_ = read_friction(p);
  pair_ = {kn, ratio * kn, damping_ratio_from_restitution(e)};
  wall_ = {kw, ratio * kw, damping_ratio_from_restitution(e_wall)};
}

TimeScales LinearSpringDashpot::time_scales(double, double mass_kg, double) const {
  TimeScales t;  // no elastic moduli: no Rayleigh step
  t.contact_s = linear_contact_time(pair_.kn, 0.5 * mass_kg, e_);
  return t;
}

}  // namespace kiln::particles::contact
