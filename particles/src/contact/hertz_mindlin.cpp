#include "contact/hertz_mindlin.hpp"

namespace kiln::particles::contact {

HertzMindlin::HertzMindlin(const Params& p) {
  youngs_ = p.number("youngs_modulus_Pa", Range::positive());
  poisson_ = p.number("poisson_ratio", Range::right_open(-1, 0.5));
  const double ew = p.number_or("wall_youngs_modulus_Pa", youngs_, Range::positive());
  const double nuw = p.number_or("wall_poisson_ratio", poisson_, Range::right_open(-1, 0.5));
  const auto [e, e_wall] = read_restitution(p);
  friction_ = read_friction(p);
  pair_ = {effective_modulus(youngs_, poisson_, youngs_, poisson_),
           effective_shear_modulus(youngs_, poisson_, youngs_, poisson_), damping_ratio_from_restitution(e), 0};
  // A wall is a body of infinite radius and mass: R* = R, m* = m.
  wall_ = {effective_modulus(youngs_, poisson_, ew, nuw), effective_shear_modulus(youngs_, poisson_, ew, nuw),
           damping_ratio_from_restitution(e_wall), 0};
  for (auto* law : {&pair_, &wall_}) law->damping_ratio_t = std::sqrt(4.0 * law->g_star / law->e_star);
}

TimeScales HertzMindlin::time_scales(double radius_m, double mass_kg, double speed) const {
  TimeScales t;
  const double density = mass_kg / (4.0 / 3.0 * M_PI * radius_m * radius_m * radius_m);
  t.rayleigh_s = rayleigh_time_step(radius_m, density, youngs_, poisson_);
  // Hertz impact duration (Johnson 1985, eq. 11.24): t = 2.868 (m*^2 / (R* E*^2 v))^(1/5).
  const double m_eff = 0.5 * mass_kg, r_eff = 0.5 * radius_m;
  t.contact_s = 2.868 * std::pow(m_eff * m_eff / (r_eff * pair_.e_star * pair_.e_star * speed), 0.2);
  return t;
}

}  // namespace kiln::particles::contact
