// The drag correlations of kiln/correlations/drag.hpp against values worked out from the published
// equations (mpmath, 30 digits), their limits (Stokes 24/Re, Newton 0.44, Ergun's viscous and
// inertial terms), Gidaspow's per-volume forms (eq. 5.67-5.68, which kiln-fluid's bed drag used to
// evaluate itself) and the continuity, or the documented jump, of their switches.
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/correlations/drag.hpp"

namespace kiln::drag {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double rho = 1.2, mu = 1.9e-5, d = 3.256e-3;  // air near 20 C, 3.256 mm beads (rocky seed Table 3)

// Gidaspow (1994) eq. 5.68 (vertical-powder-dryer eq. 3-5) as printed, per volume, Re = eps rho |u| d / mu.
double wen_yu_per_volume_as_printed(double eps, double u) {
  const double re = eps * rho * u * d / mu;
  const double cd = re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44;
  return 0.75 * cd * eps * (1 - eps) * rho * u / d * std::pow(eps, -2.65);
}
// Gidaspow (1994) eq. 5.67 (Ergun) as printed, per volume.
double ergun_per_volume_as_printed(double eps, double u) {
  return 150 * (1 - eps) * (1 - eps) * mu / (eps * d * d) + 1.75 * (1 - eps) * rho * u / d;
}

TEST(DragCorrelations, ReynoldsNumberAndStokesDrag) {
  EXPECT_DOUBLE_EQ(particle_reynolds(1.2, 2e-3, 0.5, 2e-5), 60.0);  // 1.2 * 2e-3 * 0.5 / 2e-5
  EXPECT_DOUBLE_EQ(stokes_coefficient(mu, d), 3 * pi * mu * d);
  // Cd Re = 24 is Stokes' law: beta = pi/8 mu d 24 = 3 pi mu d.
  EXPECT_NEAR(beta_from_cd_re(24.0, mu, d) / stokes_coefficient(mu, d), 1.0, 1e-15);
  // n = (1 - eps) / V_p spheres per m^3.
  EXPECT_NEAR(per_volume(1.0, 0.4, d) * pi * d * d * d / 6 / 0.6, 1.0, 1e-14);
}

TEST(DragCorrelations, SchillerNaumannPublishedValuesAndLimits) {
  EXPECT_NEAR(schiller_naumann_cd_re(1.0), 27.6, 1e-12);                             // 24 (1 + 0.15)
  EXPECT_NEAR(schiller_naumann_cd_re(100.0) / 100.0, 1.0917310910948730, 1e-14);    // mpmath
  EXPECT_DOUBLE_EQ(schiller_naumann_cd_re(0.0), 24.0);                               // Stokes: Cd = 24/Re
  EXPECT_NEAR(schiller_naumann_cd_re(1e-8) / 24.0, 1.0, 1e-6);
  for (double re : {1e3, 1e4, 1e5}) EXPECT_DOUBLE_EQ(schiller_naumann_cd_re(re) / re, 0.44) << re;  // Newton
  // The max() switches where the branches meet (Re = 988.95): continuous.
  EXPECT_NEAR(schiller_naumann_cd_re(988.9478531 * (1 - 1e-9)) / schiller_naumann_cd_re(988.9478531 * (1 + 1e-9)), 1.0,
              1e-8);
  EXPECT_NEAR(schiller_naumann_beta(0.5, 0.0, mu, d) / stokes_coefficient(mu, d), 1.0, 1e-15);  // no voidage term
}

TEST(DragCorrelations, WenYuPublishedValueAndGidaspowsPerVolumeForm) {
  // eps = 0.9, Re = 50: x = 45, Cd(45) = 1.62690433, beta_i / (pi/8 mu d) = x Cd eps^-2.65 = 96.79031 (mpmath).
  EXPECT_NEAR(wen_yu_cd_re(45.0) / 45.0, 1.6269043311575817, 1e-14);
  EXPECT_NEAR(wen_yu_beta(0.9, 50.0, mu, d) / (pi / 8 * mu * d), 96.790309616896826, 1e-11);
  // Its Cd switch at x = 1000 as Gidaspow writes it: 0.438 below, 0.44 above (a 0.4 % jump).
  EXPECT_NEAR(wen_yu_cd_re(1000 * (1 - 1e-12)) / 1000, 0.43828814001999694, 1e-12);
  EXPECT_DOUBLE_EQ(wen_yu_cd_re(1000.0) / 1000, 0.44);
  // Stokes at eps = 1.
  EXPECT_NEAR(wen_yu_beta(1.0, 0.0, mu, d) / stokes_coefficient(mu, d), 1.0, 1e-15);
  // n beta_i is eq. 5.68 as printed (per volume, the form kiln-fluid's [fluid.prescribed.drag] used).
  for (double eps : {0.8, 0.9, 0.99})
    for (double u : {1e-3, 0.1, 2.0, 50.0}) {
      const double re = particle_reynolds(rho, d, u, mu);
      EXPECT_NEAR(per_volume(wen_yu_beta(eps, re, mu, d), eps, d) / wen_yu_per_volume_as_printed(eps, u), 1.0, 1e-13)
          << eps << " " << u;
    }
}

TEST(DragCorrelations, ErgunViscousAndInertialTerms) {
  // Re = 0: only the viscous term, 150 (1 - eps)^2 mu / (eps d^2) per volume.
  for (double eps : {0.36, 0.4, 0.6}) {
    EXPECT_NEAR(per_volume(ergun_beta(eps, 0.0, mu, d), eps, d) / (150 * (1 - eps) * (1 - eps) * mu / (eps * d * d)), 1.0,
                1e-14);
    // Linear in Re with slope pi mu d / 6 * 1.75: the inertial term 1.75 (1 - eps) rho |u| / d per volume.
    const double slope = (ergun_beta(eps, 200.0, mu, d) - ergun_beta(eps, 100.0, mu, d)) / 100.0;
    EXPECT_NEAR(slope / (pi * mu * d / 6 * 1.75), 1.0, 1e-10);
    for (double u : {1e-3, 0.5, 2.18, 30.0})
      EXPECT_NEAR(per_volume(ergun_beta(eps, particle_reynolds(rho, d, u, mu), mu, d), eps, d) /
                      ergun_per_volume_as_printed(eps, u),
                  1.0, 1e-13)
          << eps << " " << u;
  }
}

TEST(DragCorrelations, GidaspowSwitchesAtPointEight) {
  for (double re : {0.0, 1.0, 100.0, 5000.0}) {
    EXPECT_EQ(gidaspow_beta(0.8 - 1e-12, re, mu, d), ergun_beta(0.8 - 1e-12, re, mu, d)) << re;
    EXPECT_EQ(gidaspow_beta(0.8, re, mu, d), wen_yu_beta(0.8, re, mu, d)) << re;
    EXPECT_EQ(gidaspow_beta(0.95, re, mu, d), wen_yu_beta(0.95, re, mu, d)) << re;
  }
  // The jump Gidaspow's switch is known for: at Re = 1, Ergun is 150 * 0.2 / 0.8 + 1.75 = 39.25 (x pi mu d / 6),
  // Wen-Yu 0.8 * 24 (1 + 0.15 0.8^0.687) 0.8^-2.65 / (8 / 6) = 28.2 in the same unit.
  const double ergun = gidaspow_beta(0.8 - 1e-12, 1.0, mu, d) / (pi * mu * d / 6);
  const double wen_yu = gidaspow_beta(0.8, 1.0, mu, d) / (pi * mu * d / 6);
  EXPECT_NEAR(ergun, 39.25, 1e-9);
  EXPECT_NEAR(wen_yu, 6.0 / 8.0 * 24 * (1 + 0.15 * std::pow(0.8, 0.687)) * std::pow(0.8, -2.65), 1e-12);
}

TEST(DragCorrelations, HuilinGidaspowBlendIsSmoothAndEndsOnItsParents) {
  EXPECT_DOUBLE_EQ(huilin_gidaspow_ergun_weight(0.8), 0.5);
  EXPECT_NEAR(huilin_gidaspow_ergun_weight(0.75), 0.97579458330085390, 1e-15);  // mpmath
  // arctan(262.5 (0.8 - eps)) / pi + 1/2 = 0.99 where 262.5 (0.8 - eps) = tan(0.49 pi) = 31.82: eps = 0.679.
  EXPECT_GT(huilin_gidaspow_ergun_weight(0.678), 0.99);
  EXPECT_LT(huilin_gidaspow_ergun_weight(0.679), 0.99);
  EXPECT_LT(huilin_gidaspow_ergun_weight(0.922), 0.01);
  for (double re : {1.0, 100.0}) {
    const double psi = huilin_gidaspow_ergun_weight(0.77);
    EXPECT_NEAR(huilin_gidaspow_beta(0.77, re, mu, d),
                psi * ergun_beta(0.77, re, mu, d) + (1 - psi) * wen_yu_beta(0.77, re, mu, d), 1e-18);
    EXPECT_NEAR(huilin_gidaspow_beta(0.8 - 1e-9, re, mu, d) / huilin_gidaspow_beta(0.8 + 1e-9, re, mu, d), 1.0, 1e-6);
  }
}

TEST(DragCorrelations, DiFeliceRichardsonZakiGanserMorsiAlexander) {
  // Di Felice eq. 8 at x = 10: chi = 3.12637701 (mpmath); Dallavalle's x Cd = (0.63 sqrt 10 + 4.8)^2 = 46.1344553.
  EXPECT_NEAR(di_felice_exponent(10.0), 3.1263770133200130, 1e-14);
  EXPECT_NEAR(di_felice_cd_re(10.0), 46.134455288698358, 1e-12);
  EXPECT_NEAR(di_felice_beta(1.0, 0.0, mu, d) / stokes_coefficient(mu, d), 23.04 / 24.0, 1e-14);
  // Li-Mason eq. 6-7: Gibilaro's Cd = 0.4^1.8/3 (7 + 360 / (eps Re)) eps^-2.8; Ergun's drag at eps = 0.4.
  EXPECT_NEAR(richardson_zaki_cd_re(0.6, 20.0) / 20.0, std::pow(0.4, 1.8) / 3 * (7 + 360 / 12.0) * std::pow(0.6, -2.8),
              1e-14);
  for (double re : {0.5, 50.0, 500.0})
    EXPECT_NEAR(richardson_zaki_beta(0.4, re, mu, d) / ergun_beta(0.4, re, mu, d), 1.0, 1e-12) << re;
  // Ganser for a sphere is 24/Re (1 + 0.1118 Re^0.6567) + 0.4305 / (1 + 3305 / Re) (eq. 22 with K1 = K2 = 1).
  const GanserShape sphere = ganser_shape(1.0);
  EXPECT_DOUBLE_EQ(sphere.stokes_factor, 1.0);
  EXPECT_NEAR(ganser_cd_re(100.0, sphere) / 100.0, 0.24 * (1 + 0.1118 * std::pow(100.0, 0.6567)) + 0.4305 / 34.05, 1e-14);
  // Morsi-Alexander, band 10 <= Re < 100: Cd = 0.6167 + 46.5/Re - 116.67/Re^2.
  EXPECT_NEAR(morsi_alexander_cd_re(50.0) / 50.0, 0.6167 + 46.5 / 50 - 116.67 / 2500, 1e-14);
  EXPECT_NEAR(morsi_alexander_beta(0.5, 0.0, mu, d) / stokes_coefficient(mu, d), 1.0, 1e-15);
}

}  // namespace
}  // namespace kiln::drag
