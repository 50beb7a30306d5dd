#include "contact/walton_hysteresis.hpp"

namespace kiln::particles::contact {

WaltonHysteresis::WaltonHysteresis(const Params& p) {
  const double ep = p.number("loading_stiffness_modulus_Pa", Range::positive());
  const double eb = p.number_or("wall_loading_stiffness_modulus_Pa", ep, Range::positive());
  const auto [e, e_wall] = read_restitution(p);
  friction_ = read_friction(p);
  const double mu_d = p.number_or("dynamic_friction", friction_.particles.sliding,
                                  Range::closed(0, friction_.particles.sliding));
  const double mu_dw = p.number_or("wall_dynamic_friction", std::min(mu_d, friction_.walls.sliding),
                                   Range::closed(0, friction_.walls.sliding));
  pair_ = {ep, 1.0 / (e * e), mu_d};
  wall_ = {ep * eb / (ep + eb), 1.0 / (e_wall * e_wall), mu_dw};
}

TimeScales WaltonHysteresis::time_scales(double radius_m, double mass_kg, double) const {
  TimeScales t;  // loading quarter period plus unloading quarter period (velocity independent)
  const double m_eff = 0.5 * mass_kg, k_load = 2.0 * pair_.modulus * 0.5 * radius_m;
  t.contact_s = 0.5 * M_PI * (std::sqrt(m_eff / k_load) + std::sqrt(m_eff / (k_load * pair_.inv_eps2)));
  return t;
}

}  // namespace kiln::particles::contact
