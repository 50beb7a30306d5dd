#pragma once
// Gas-particle drag correlations, written once for both solvers (docs/developing.md, "Adding a drag
// law"). kiln-particles applies them per particle ([drag], particles/src/drag/registry.cpp),
// kiln-fluid per volume of a prescribed bed ([fluid.prescribed.drag], fluid/src/sources/registry.cpp).
//
// Every law gives the per-particle coefficient beta_i [kg/s] of F_drag,i = beta_i (u_g - u_p,i),
// u_g interstitial, in Gidaspow's (1994) two-fluid "model A" convention: beta carries only the drag,
// the pressure-gradient force -V_p grad p is separate and the gas momentum equation carries
// -eps grad p. The volume coefficient of a bed of n = (1 - eps) / V_p such particles per m^3 is
// beta_vol = n beta_i [kg/(m^3 s)] (per_volume), so that a fixed bed has eps grad p = beta_vol u_g.
// The papers give beta_vol (Gidaspow eq. 5.67-5.68) or a force (Di Felice, Li-Mason); each header
// comment shows the step to beta_i.
//
// The laws are functions of (eps, Re, mu, d), Re = rho d |u_g - u_p| / mu on the interstitial slip
// (particle_reynolds), and work with Cd Re, which stays finite as Re -> 0: beta is finite for a
// particle at rest (the Stokes limit 3 pi mu d for the single-sphere laws).

namespace kiln::drag {

/// Particle Reynolds number on the interstitial slip, rho_g d |u_g - u_p| / mu_g (rocky seed eq. 21).
[[nodiscard]] double particle_reynolds(double gas_density, double diameter, double slip_speed, double viscosity);
/// Stokes drag of a sphere, 3 pi mu d [kg/s] (Stokes 1851): the Re -> 0 limit of the single-sphere laws.
[[nodiscard]] double stokes_coefficient(double viscosity, double diameter);
/// beta_i from a drag coefficient given as Cd Re (Li-Mason 2002 eq. 4 with A_p = pi d^2 / 4):
/// beta_i = Cd (pi d^2 / 4) rho |w| / 2 = (pi / 8) mu d (Cd Re).
[[nodiscard]] double beta_from_cd_re(double cd_times_re, double viscosity, double diameter);
/// beta_vol = n beta_i with n = (1 - eps) / (pi d^3 / 6) spheres per m^3 [kg/(m^3 s)].
[[nodiscard]] double per_volume(double beta_per_particle, double porosity, double diameter);

/// Schiller & Naumann (1933), Z. Ver. Dtsch. Ing. 77, 318, with Newton's constant above Re ~ 1000:
///   Cd = max(24/Re (1 + 0.15 Re^0.687), 0.44)      (Li-Mason 2002 eq. 5; rocky seed eq. 20)
/// returned as Cd Re = max(24 (1 + 0.15 Re^0.687), 0.44 Re), finite at Re = 0 (Stokes: 24).
/// The max() switches at Re = 989, where the two branches meet (continuous); Wen-Yu's Cd below
/// switches at 1000 instead, as Gidaspow writes it (a 0.4 % jump).
[[nodiscard]] double schiller_naumann_cd_re(double reynolds);
/// A single sphere in unbounded gas (no voidage correction): beta_from_cd_re of the above.
[[nodiscard]] double schiller_naumann_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Wen & Yu (1966), Chem. Eng. Prog. Symp. Ser. 62, 100, as in Gidaspow (1994) eq. 5.68 (rocky seed
/// eq. 26; vertical-powder-dryer-liquid-bridge.txt eq. 3-5): with the superficial-slip Reynolds
/// number x = eps Re,
///   Cd = 24/x (1 + 0.15 x^0.687)   (x < 1000),   Cd = 0.44   (x >= 1000)
///   beta_vol = 3/4 Cd eps (1 - eps) rho |w| eps^-2.65 / d        [kg/(m^3 s)]
/// Per particle (beta_vol V_p / (1 - eps)): beta_i = pi/8 mu d (x Cd) eps^-2.65. Fitted for eps >= 0.8.
/// wen_yu_cd_re returns x Cd(x), finite at x = 0.
[[nodiscard]] double wen_yu_cd_re(double superficial_reynolds);
[[nodiscard]] double wen_yu_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Ergun (1952), Chem. Eng. Prog. 48, 89, in Gidaspow's (1994) two-fluid form (eq. 5.67;
/// vertical-powder-dryer eq. 3, eps < 0.8 line; zhou-2025-coke-silo-cfd-dem.txt eq. 3):
///   beta_vol = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho |w| / d     [kg/(m^3 s)]
/// Per particle: beta_i = pi mu d / 6 (150 (1 - eps) / eps + 1.75 Re) (viscous + inertial term).
/// A fixed bed then has eps grad p = n beta_i u_g = Ergun's pressure drop.
[[nodiscard]] double ergun_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Gidaspow (1994), Multiphase Flow and Fluidization, Academic Press, eq. 5.67-5.68: Ergun below
/// eps = 0.8 and Wen-Yu at and above it. The switch is discontinuous (a jump of up to ~2x at
/// eps = 0.8); huilin_gidaspow blends the two smoothly.
[[nodiscard]] double gidaspow_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Lu Huilin & Gidaspow (2003), Ind. Eng. Chem. Res. 42, 2390 (rocky seed eq. 25-28): Ergun and
/// Wen-Yu blended by
///   psi = arctan(150 * 1.75 (0.8 - eps)) / pi + 0.5,   beta = psi beta_Ergun + (1 - psi) beta_WenYu
/// which is smooth in eps (psi = 1/2 at eps = 0.8, > 0.99 below 0.679, < 0.01 above 0.921).
[[nodiscard]] double huilin_gidaspow_ergun_weight(double porosity);
[[nodiscard]] double huilin_gidaspow_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Di Felice (1994), Int. J. Multiphase Flow 20(1), 153: the single-sphere drag at the superficial
/// slip (x = eps Re, Dallavalle's Cd = (0.63 + 4.8 x^-1/2)^2, Di Felice eq. 3) times the voidage
/// function eps^-chi with
///   chi = 3.7 - 0.65 exp(-(1.5 - log10 x)^2 / 2)                         (Di Felice eq. 8)
/// Di Felice's force F = Cd pi d^2/8 rho eps^2 |w| w eps^-chi balances the buoyant weight in a
/// fluidised bed, which is the model-A drag divided by eps: so here
///   beta_i = eps F / |w| = pi/8 mu d (0.63 sqrt(x) + 4.8)^2 eps^(2 - chi).
/// At eps = 1 and Re -> 0 this is 2.88 pi mu d (Dallavalle's 23.04/Re, 4 % below Stokes).
[[nodiscard]] double di_felice_exponent(double superficial_reynolds);
[[nodiscard]] double di_felice_cd_re(double superficial_reynolds);  // x Cd(x) = (0.63 sqrt(x) + 4.8)^2
[[nodiscard]] double di_felice_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Li & Mason (2002), Drying Technology 20(2), 255, eq. 6-7 (li-mason-2002-dem-air-drying.txt):
/// the single-particle Cd_s (Schiller-Naumann, eq. 5) corrected for the neighbours in
/// Richardson-Zaki form, Cd = Cd_s eps^-n (eq. 6), with the exponent obtained by equating it with
/// Gibilaro et al.'s (1985) improved Ergun equation (Ergun matched at eps = 0.4, eps^-4.8):
///   n = 2.8 - log[ 0.4^1.8 / (3 Cd_s) (7 + 600 (1 - 0.4) / (eps Re)) ] / log eps        (eq. 7)
/// (the seed's typesetting of eq. 7 is damaged; this is the reading that matches its derivation).
/// Hence Cd = 0.4^1.8 / 3 (7 + 360 / (eps Re)) eps^-2.8 for every eps, which is evaluated here in
/// that form (no 0/0 at eps = 1). Li-Mason's F_D = Cd pi d^2/8 rho |w| w is the whole fluid force
/// on the particle (pressure share included); the model-A drag is eps times it:
///   beta_i = pi/8 mu d eps Cd Re.
/// At eps = 0.4 this is Ergun's drag exactly; at eps = 1 Gibilaro's single sphere, Cd = 23.1/Re + 0.448.
[[nodiscard]] double richardson_zaki_exponent(double porosity, double reynolds);  // n of eq. 7 (eps < 1)
[[nodiscard]] double richardson_zaki_cd_re(double porosity, double reynolds);     // Cd Re of eq. 6
[[nodiscard]] double richardson_zaki_beta(double porosity, double reynolds, double viscosity, double diameter);

/// Ganser (1993), Powder Technol. 77, 143 (rocky seed eq. 22-24): drag of isometric non-spherical
/// particles through the Stokes and Newton shape factors of the sphericity phi (surface of the
/// volume-equivalent sphere / particle surface), with d_p the volume-equivalent diameter, the
/// projected-area diameter taken equal to it (isometric shapes) and no wall (d_p / D -> 0):
///   K1 = (1/3 + 2/3 phi^-1/2)^-1                       (eq. 23)
///   K2 = 10^(1.8148 (-log10 phi)^0.5743)               (eq. 24)
///   Cd / K2 = 24/(Re K1 K2) (1 + 0.1118 (Re K1 K2)^0.6567) + 0.4305 / (1 + 3305/(Re K1 K2))   (eq. 22)
/// valid for Re K1 K2 <= 1e5. phi = 1 gives a sphere (K1 = K2 = 1).
struct GanserShape {
  double stokes_factor = 1;  // K1
  double newton_factor = 1;  // K2
};
[[nodiscard]] GanserShape ganser_shape(double sphericity);
/// Cd Re of eq. 22 (finite at Re = 0: 24 / K1).
[[nodiscard]] double ganser_cd_re(double reynolds, const GanserShape& shape);

/// Morsi & Alexander (1972), J. Fluid Mech. 55(2), 193, Table 1: the standard drag curve of a
/// sphere fitted piecewise as Cd = a1 + a2/Re + a3/Re^2 over eight Re ranges from 0 to 5e4
/// (beyond 5e4 the last range is extended). Returned as Cd Re = a1 Re + a2 + a3/Re.
[[nodiscard]] double morsi_alexander_cd_re(double reynolds);
[[nodiscard]] double morsi_alexander_beta(double porosity, double reynolds, double viscosity, double diameter);

}  // namespace kiln::drag
