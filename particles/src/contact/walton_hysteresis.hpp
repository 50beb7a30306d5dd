#pragma once
// Walton linear hysteresis with a linear elastic-frictional tangential spring (Walton 1993; Rocky
// seed eq. 4-14):
//   loading  (ds_n >= 0): F_n = min(F_n_prev + K_nu ds_n, K_nl s_n)            (eq. 4)
//   unloading (ds_n < 0): F_n = max(F_n_prev + K_nu ds_n, 0.001 K_nl s_n)      (eq. 5)
//   K_npl = E_p L_p (eq. 7), K_nbl = E_b L_p (eq. 8), series pairs (eq. 9, 11), K_nu = K_nl / eps^2
//   (eq. 10, 12), with L_p the particle diameter and eps the restitution coefficient (e = eps).
//   tangential: F_t = min(F_t_prev + K_nl ds_t, mu F_n), static mu_s until sliding starts, then the
//   dynamic mu_d until |F_t| falls below mu_d F_n (eq. 13-14).
// History per contact: tangential spring (3), previous normal force, previous overlap, sliding flag.
#include "contact/contact_kernel.hpp"

namespace kiln::particles::contact {

/// Eq. 4-5: the new normal force from the previous one, the overlap change and the overlap.
inline double walton_normal_force(double f_prev, double k_load, double k_unload, double ds, double s) {
  if (ds >= 0) return std::min(f_prev + k_unload * ds, k_load * s);
  return std::max(f_prev + k_unload * ds, 0.001 * k_load * s);
}

struct WaltonLaw {
  static constexpr int stride = 6;
  double modulus = 0;  // K_nl = 2 modulus R*: E_p for pairs (eq. 9), E_p E_b/(E_p + E_b) for walls (eq. 11)
  double inv_eps2 = 1, mu_dynamic = 0;

  NormalForce normal(double delta, double, double r_eff, double, double* hist) const {
    const double k_load = 2.0 * modulus * r_eff;
    NormalForce f;
    f.elastic = walton_normal_force(hist[3], k_load, k_load * inv_eps2, delta - hist[4], delta);
    f.total = f.elastic;
    f.kt = k_load;  // eq. 13
    hist[3] = f.elastic;
    hist[4] = delta;
    return f;
  }
  void limit(Vec3& ft, Vec3& s, const Vec3& vt, const NormalForce& nf, double* hist, double mu_static) const {
    const double fn = std::max(nf.total, 0.0);
    const double ft2 = dem::dot(ft, ft);
    bool sliding = hist[5] != 0.0;
    if (!sliding && ft2 > mu_static * mu_static * fn * fn) sliding = true;
    else if (sliding && ft2 < mu_dynamic * mu_dynamic * fn * fn) sliding = false;
    if (sliding) coulomb_limit(mu_dynamic, ft, s, vt, nf);
    hist[5] = sliding ? 1.0 : 0.0;
  }
};

class WaltonHysteresis final : public LawContact<WaltonLaw> {
 public:
  explicit WaltonHysteresis(const Params& p);
  [[nodiscard]] TimeScales time_scales(double radius_m, double mass_kg, double speed) const override;
};

}  // namespace kiln::particles::contact
