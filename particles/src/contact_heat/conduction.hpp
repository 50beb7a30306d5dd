#pragma once
// Contact conduction models and their pure formulas.
//
// chaudhuri: static conduction through the Hertz contact area (Chaudhuri et al. 2006, as used by
//   the coke-silo seed, Zhou 2025, and the rotary-drum seed eq. 45-46):
//     Q_ij = k_c (T_j - T_i),  k_c = 4 k_i k_j / (k_i + k_j) * (3 F_N R* / (4 E*))^(1/3)
//   (for equal conductivities k_c = 2 k a with a the Hertz contact radius). Walls with a
//   temperature use the wall conductivity and the particle-wall E*.
// sun_chen: impact conduction (Sun & Chen 1988; Li-Mason eq. 20-25), per DEM step dt:
//     Q = (T_2 - T_1) pi r_c^2 dt^(1/2) / ((rho_1 c_1 k_1)^(-1/2) + (rho_2 c_2 k_2)^(-1/2))   (eq. 21)
//   with r_c the radius of the circle where the two undeformed spheres intersect (eq. 22-23) or
//   where a sphere cuts a plane (eq. 24-25). (The exponents -1/2 are the dimensionally consistent
//   reading of the scanned eq. 20-21.) Note: eq. 21 sums dt^(1/2) over the steps of a contact, so
//   its total depends on the DEM step, as in the paper.
// wall_conduction: only particle-wall heat, the chaudhuri formula against walls at a fixed
//   temperature (rotary-drum seed eq. 45-46 with the heated drum wall).
#include <cmath>
#include <optional>

#include "contact_heat/contact_heat_model.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::contact_heat {

/// Hertz contact radius a = (3 F R* / (4 E*))^(1/3) [m] (rotary-drum seed eq. 46, bracket).
inline double hertz_contact_radius(double normal_force_N, double r_eff_m, double e_star_Pa) {
  return std::cbrt(3.0 * normal_force_N * r_eff_m / (4.0 * e_star_Pa));
}
/// Chaudhuri conductance k_c [W/K] (rotary-drum seed eq. 46).
inline double chaudhuri_conductance(double k1, double k2, double contact_radius_m) {
  return 4.0 * k1 * k2 / (k1 + k2) * contact_radius_m;
}
/// Radius of the circle where spheres of radii r1, r2 with centres d apart intersect (Li-Mason
/// eq. 22-23), 0 when they do not.
inline double lens_radius(double r1, double r2, double d) {
  if (d >= r1 + r2 || d <= std::abs(r1 - r2)) return 0.0;
  const double a = (d * d + r1 * r1 - r2 * r2) / (2.0 * d);
  return std::sqrt(std::max(r1 * r1 - a * a, 0.0));
}
/// Circle where a sphere of radius r cuts a plane at overlap delta (Li-Mason eq. 24-25).
inline double plane_cut_radius(double r, double delta) {
  return delta <= 0 ? 0.0 : std::sqrt(std::max(r * r - (r - delta) * (r - delta), 0.0));
}
/// Li-Mason eq. 21: heat [J] into body 1 during dt through a contact of radius rc.
inline double sun_chen_heat_J(double t1, double t2, double rc, double dt, double effusivity1, double effusivity2) {
  return (t2 - t1) * M_PI * rc * rc * std::sqrt(dt) / (1.0 / effusivity1 + 1.0 / effusivity2);
}

class Chaudhuri final : public ContactHeatModel {
 public:
  explicit Chaudhuri(const Params& p, bool pairs = true);
  void configure(const HeatMaterial& m) override;
  [[nodiscard]] bool needs_normal_force() const override { return true; }
  void pair_heat(const HeatContacts& c, HeatRates& out) const override;
  void wall_heat(const HeatContacts& c, HeatRates& out) const override;

 private:
  bool pairs_ = true;
  std::optional<double> youngs_, poisson_;  // fallback moduli when the contact model has none
};

class SunChen final : public ContactHeatModel {
 public:
  explicit SunChen(const Params& p);
  void pair_heat(const HeatContacts& c, HeatRates& out) const override;
  void wall_heat(const HeatContacts& c, HeatRates& out) const override;
};

/// Walls only (rotary-drum seed eq. 45-46): built as Chaudhuri without the pair term.
std::unique_ptr<ContactHeatModel> make_wall_conduction(const Params& p);

}  // namespace kiln::particles::contact_heat
