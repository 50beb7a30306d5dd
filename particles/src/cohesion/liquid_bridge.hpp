#pragma once
// Pendular liquid bridges between two spheres and between a sphere and a wall: the capillary force
// laws, the rupture distance and the lubrication (viscous) forces, as pure functions of the bridge
// geometry. Lengths in m, volumes in m3, forces in N.
//
// Radius conventions (docs/dem.md, "Cohesion"):
//  - capillary radius R of a pair: the harmonic mean 2 R1 R2 / (R1 + R2) (the particle radius for
//    equal spheres, as in Mikami et al. 1998 and the seed; Willett et al. 2000 use it for unequal
//    spheres, from the Derjaguin approximation); of a sphere and a wall: the sphere's radius (Mikami)
//    or the plane limit 2 R1 of the harmonic mean (Willett);
//  - viscous radius of a pair: the reduced radius R1 R2 / (R1 + R2), with which the sphere-plane
//    lubrication laws (seed eq. 17-18, Goldman, Cox & Brenner 1967) give the exact two-sphere
//    Reynolds limit 6 pi mu R*^2 v / H; of a sphere and a wall: the sphere's radius.
#include <algorithm>
#include <cmath>

namespace kiln::particles::cohesion {

/// A, B, C of Mikami's regression F / (pi gamma R) = exp(A H/R + B) + C.
struct MikamiCoefficients {
  double a = 0, b = 0, c = 0;
};

/// Between two particles: seed eq. 11-13 (Mikami, Kamiya & Horio 1998, Chem. Eng. Sci. 53:1927,
/// eq. 11-13) with v_hat = V / R^3 and theta in rad. C = 0.0042 ln v_hat + 0.078 as in Mikami et al.:
/// the seed prints 0.78, which would leave a force of 0.78 pi gamma R at any separation and exceed the
/// contact limit 2 pi gamma R cos(theta) (docs/dem.md).
inline MikamiCoefficients mikami_pair_coefficients(double v_hat, double theta_rad) {
  const double l = std::log(v_hat);
  return {-1.1 * std::pow(v_hat, -0.53), (-0.34 * l - 0.96) * theta_rad * theta_rad - 0.019 * l + 0.48,
          0.0042 * l + 0.078};
}

/// Between a particle and a wall: seed eq. 14-16 (Mikami et al. 1998, eq. 14-16).
inline MikamiCoefficients mikami_wall_coefficients(double v_hat, double theta_rad) {
  const double l = std::log(v_hat);
  return {-1.9 * std::pow(v_hat, -0.51), (-0.016 * l - 0.76) * theta_rad * theta_rad - 0.12 * l + 1.2,
          0.013 * l + 0.18};
}

/// Capillary force of seed eq. 10, F = pi gamma R [exp(A H/R + B) + C], at separation H >= 0
/// (attractive, >= 0; the regression's C can make it negative far out: clamped at zero).
inline double mikami_force(const MikamiCoefficients& k, double radius_m, double separation_m,
                           double surface_tension_N_per_m) {
  const double f = std::exp(k.a * separation_m / radius_m + k.b) + k.c;
  return M_PI * surface_tension_N_per_m * radius_m * std::max(f, 0.0);
}

/// Willett, Adams, Johnson & Seville 2000 (Langmuir 16:9396), closed-form approximation for equal and
/// (with the harmonic-mean R) unequal spheres:
///   F = 2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2),   S+ = (S / 2) sqrt(R / V).
/// At contact (S = 0) it is the small-volume limit 2 pi R gamma cos(theta).
inline double willett_force(double radius_m, double separation_m, double volume_m3, double surface_tension_N_per_m,
                            double theta_rad) {
  const double s = 0.5 * separation_m * std::sqrt(radius_m / volume_m3);
  return 2.0 * M_PI * radius_m * surface_tension_N_per_m * std::cos(theta_rad) / (1.0 + 2.1 * s + 10.0 * s * s);
}

/// Rupture distance of seed eq. 19 (Lian, Thornton & Adams 1993): H_cr = (1 + theta/2) V^(1/3).
inline double rupture_distance(double volume_m3, double theta_rad) {
  return (1.0 + 0.5 * theta_rad) * std::cbrt(volume_m3);
}

/// Normal viscous force coefficient of seed eq. 18: F_v,n = 6 pi mu R v_n R/H, returned as
/// F_v,n / v_n [N s/m] (the sphere-plane Reynolds lubrication force, Brenner 1961).
inline double viscous_normal_coefficient(double viscosity_Pa_s, double radius_m, double separation_m) {
  return 6.0 * M_PI * viscosity_Pa_s * radius_m * radius_m / separation_m;
}

/// Tangential viscous force coefficient of seed eq. 17: F_v,t = 6 pi mu R v_t (8/15 ln(R/H) + 0.9588)
/// (Goldman, Cox & Brenner 1967), as F_v,t / v_t [N s/m]; not negative (H beyond 6 R).
inline double viscous_tangential_coefficient(double viscosity_Pa_s, double radius_m, double separation_m) {
  const double shape = 8.0 / 15.0 * std::log(radius_m / separation_m) + 0.9588;
  return 6.0 * M_PI * viscosity_Pa_s * radius_m * std::max(shape, 0.0);
}

}  // namespace kiln::particles::cohesion
