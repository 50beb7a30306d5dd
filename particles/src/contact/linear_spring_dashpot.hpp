#pragma once
// Linear spring-dashpot with Coulomb friction (Cundall & Strack 1979; Li-Mason eq. 1-3):
//   Fn = -K_n delta_n - eta_n v_n,   Ft = -K_t delta_t - eta_t v_t,   |Ft| <= mu Fn.
// eta_n = 2 alpha sqrt(m* K_n) with alpha = -ln e / sqrt(pi^2 + ln^2 e) gives restitution e
// exactly; the contact then lasts t_c = pi / sqrt(K_n/m* - (eta_n / 2m*)^2). eta_t uses the same
// damping ratio with K_t.
#include "contact/contact_kernel.hpp"

namespace kiln::particles::contact {

/// Damping coefficient eta_n [N s/m] for restitution e (Li-Mason eq. 1, Tsuji et al. 1992).
inline double linear_damping(double stiffness, double m_eff, double e) {
  return 2.0 * damping_ratio_from_restitution(e) * std::sqrt(stiffness * m_eff);
}
/// Contact duration of the damped linear oscillator [s].
inline double linear_contact_time(double stiffness, double m_eff, double e) {
  const double eta = linear_damping(stiffness, m_eff, e);
  return M_PI / std::sqrt(stiffness / m_eff - eta * eta / (4 * m_eff * m_eff));
}

struct LinearLaw {
  static constexpr int stride = 3;
  double kn = 0, kt = 0, alpha = 0;  // stiffnesses [N/m], damping ratio

  NormalForce normal(double delta, double vn, double, double m_eff, const double*) const {
    NormalForce f;
    const double cn = 2.0 * alpha * std::sqrt(kn * m_eff);
    f.elastic = kn * delta;
    f.total = f.elastic - cn * vn;
    f.kt = kt;
    f.gt = 2.0 * alpha * std::sqrt(kt * m_eff);
    return f;
  }
};

class LinearSpringDashpot final : public LawContact<LinearLaw> {
 public:
  explicit LinearSpringDashpot(const Params& p);
  [[nodiscard]] TimeScales time_scales(double radius_m, double mass_kg, double speed) const override;

 private:
  double e_ = 1;
};

}  // namespace kiln::particles::contact
