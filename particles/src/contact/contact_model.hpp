#pragma once
// A particle-particle and particle-wall contact force model ([contact] model = "..." in the scene).
//
// One virtual call per step and list: each model runs the shared loops of contact_kernel.hpp with
// its own force law inlined. The laws themselves are pure functions tested directly.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/force_context.hpp"

namespace kiln::particles::contact {

using dem::Vec3;

/// Normal force of one contact and the tangential spring constants that go with it.
struct NormalForce {
  double total = 0;    // along the normal, positive repulsive (elastic + damping) [N]
  double elastic = 0;  // elastic part (rolling torque, contact heat) [N]
  double kt = 0;       // tangential stiffness [N/m]
  double gt = 0;       // tangential damping coefficient [N s/m]
};

/// Coulomb limit |Ft| <= mu Fn with the spring reset to the limit (Li-Mason eq. 3; the spring is
/// shortened so that it alone would give the limiting force, as in Cundall & Strack 1979).
inline void coulomb_limit(double mu, Vec3& ft, Vec3& spring, const Vec3& vt, const NormalForce& nf) {
  const double limit = mu * std::max(nf.total, 0.0);
  const double ft2 = dem::dot(ft, ft);
  if (ft2 <= limit * limit) return;
  if (ft2 > 0) ft *= limit / std::sqrt(ft2);
  spring = nf.kt > 0 ? (ft + nf.gt * vt) * (-1.0 / nf.kt) : Vec3{};
}

/// Time scales a DEM step has to resolve, for the smallest particle of a run.
struct TimeScales {
  double rayleigh_s = std::numeric_limits<double>::quiet_NaN();  // Rayleigh wave step (NaN: no elastic moduli)
  double contact_s = std::numeric_limits<double>::quiet_NaN();   // contact duration at the impact speed
};

/// Friction coefficients of one contact kind (particle-particle or particle-wall).
struct Friction {
  double sliding = 0;  // Coulomb coefficient (Li-Mason eq. 3)
  double rolling = 0;  // constant directional torque coefficient (rotary-drum seed eq. 17)
};

class ContactModel {
 public:
  virtual ~ContactModel() = default;
  /// Doubles of history per contact; the first three are always the tangential spring.
  [[nodiscard]] virtual int history_stride() const { return 3; }
  /// Adds the forces and torques of the pairs of owner range `range` (see pair_loop).
  virtual void pair_forces(dem::PairContext& c, int range) const = 0;
  /// Adds the forces and torques of the touching wall candidates of slots [s0, s1).
  virtual void wall_forces(dem::WallContext& c, std::int64_t s0, std::int64_t s1) const = 0;
  /// Rayleigh step and contact duration for two spheres of this radius and mass hitting at `speed`.
  [[nodiscard]] virtual TimeScales time_scales(double radius_m, double mass_kg, double speed_m_per_s) const = 0;
  /// Effective Young's modulus E* of a particle pair and of a particle-wall contact [Pa], or 0 when
  /// the model has no elastic moduli (contact heat falls back to its own keys then).
  [[nodiscard]] virtual double pair_modulus_Pa() const { return 0; }
  [[nodiscard]] virtual double wall_modulus_Pa() const { return 0; }
};

/// Rayleigh time step of a sphere (Li, Xu & Thornton 2005, Powder Technol. 160:219, eq. 1):
/// dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766), G = E / (2 (1 + nu)).
inline double rayleigh_time_step(double radius_m, double density_kg_per_m3, double youngs_Pa, double poisson) {
  const double shear = youngs_Pa / (2.0 * (1.0 + poisson));
  return M_PI * radius_m * std::sqrt(density_kg_per_m3 / shear) / (0.1631 * poisson + 0.8766);
}

/// Viscous damping ratio that gives restitution e for a linear spring-dashpot:
/// alpha = -ln e / sqrt(pi^2 + ln^2 e) (Tsuji et al. 1992; rotary-drum seed eq. 11 as beta).
inline double damping_ratio_from_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(M_PI * M_PI + l * l);
}

}  // namespace kiln::particles::contact
