#pragma once
// Hertz-Mindlin no-slip contact with viscous damping: rotary-drum seed (Wang et al.) eq. 7-16,
// the model of EDEM and of LIGGGHTS `model hertz tangential history`.
//   Fn = 4/3 E* sqrt(R*) delta^(3/2)                          (eq. 7; the seed prints delta^3)
//   Fn_d = -2 sqrt(5/6) beta sqrt(S_n m*) v_n                 (eq. 8; the seed prints sqrt(S_n) m*)
//   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j                (eq. 9),  1/R* = 1/R_i + 1/R_j (eq. 10)
//   beta = -ln e / sqrt(ln^2 e + pi^2)                        (eq. 11), S_n = 2 E* sqrt(R* delta) (eq. 12)
//   Ft = -S_t delta_t,  Ft_d = -2 sqrt(5/6) beta sqrt(S_t m*) v_t  (eq. 14-15)
//   S_t = 8 G* sqrt(R* delta)                                 (eq. 16; delta is the normal overlap)
//   1/G* = 2 (2 - nu_i)(1 + nu_i)/E_i + 2 (2 - nu_j)(1 + nu_j)/E_j  (Mindlin 1949)
// Coulomb limit |Ft| <= mu Fn (Li-Mason eq. 3); rolling friction by constant directional torque.
#include <cmath>

#include "contact/contact_kernel.hpp"

namespace kiln::particles::contact {

/// Eq. 9: effective Young's modulus of two bodies [Pa].
inline double effective_modulus(double e1, double nu1, double e2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
}
/// Mindlin's effective shear modulus of two bodies [Pa].
inline double effective_shear_modulus(double e1, double nu1, double e2, double nu2) {
  return 1.0 / (2 * (2 - nu1) * (1 + nu1) / e1 + 2 * (2 - nu2) * (1 + nu2) / e2);
}
/// Eq. 7: elastic normal force [N] at overlap delta [m].
inline double hertz_normal_force(double e_star, double r_eff, double delta) {
  return 4.0 / 3.0 * e_star * std::sqrt(r_eff * delta) * delta;
}
/// Eq. 8 and 15: damping coefficient 2 sqrt(5/6) beta sqrt(S m*) [N s/m] for stiffness S.
inline double hertz_damping(double beta, double stiffness, double m_eff) {
  return 2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * m_eff);
}

struct HertzLaw {
  static constexpr int stride = 3;
  double e_star = 0, g_star = 0, beta = 0;
  double damping_ratio_t = 0;  // gt / cn = sqrt(S_t / S_n) = sqrt(4 G* / E*)

  NormalForce normal(double delta, double vn, double r_eff, double m_eff, const double*) const {
    const double a = std::sqrt(r_eff * delta);
    const double sn = 2.0 * e_star * a;  // eq. 12
    const double st = 8.0 * g_star * a;  // eq. 16
    const double cn = hertz_damping(beta, sn, m_eff);
    NormalForce f;
    f.elastic = 2.0 / 3.0 * sn * delta;  // = eq. 7
    f.total = f.elastic - cn * vn;
    f.kt = st;
    f.gt = cn * damping_ratio_t;
    return f;
  }
};

class HertzMindlin final : public LawContact<HertzLaw> {
 public:
  explicit HertzMindlin(const Params& p);
  [[nodiscard]] TimeScales time_scales(double radius_m, double mass_kg, double speed) const override;
  [[nodiscard]] double pair_modulus_Pa() const override { return pair_.e_star; }
  [[nodiscard]] double wall_modulus_Pa() const override { return wall_.e_star; }

 private:
  double youngs_ = 0, poisson_ = 0;
};

}  // namespace kiln::particles::contact
