#pragma once
// Interphase momentum exchange coefficients beta [kg/(m^3 s)] for a bed of fixed spheres, used in
// prescribed mode (the coupled solver receives beta from the particles instead). The gas feels
// -beta u (u interstitial), so in a uniform bed eps dp/dx = -beta U/eps with U = eps u superficial.

namespace kiln::fluid {

/// Ergun branch of the Gidaspow (1994) model: vertical-powder-dryer-liquid-bridge.txt eq. 3
/// (eps < 0.8 line) and zhou-2025-coke-silo-cfd-dem.txt eq. 3:
///   beta = 150 (1-eps)^2 mu / (eps d^2) + 1.75 (1-eps) rho |u| / d.
/// With it the VANS momentum balance reproduces Ergun's (1952) pressure drop exactly.
inline double ergun_beta(double eps, double mu, double rho, double speed, double d) {
  const double s = 1.0 - eps;
  return 150.0 * s * s * mu / (eps * d * d) + 1.75 * s * rho * speed / d;
}

/// Schiller-Naumann drag coefficient (vertical-powder-dryer eq. 4): 24/Re (1 + 0.15 Re^0.687)
/// below Re = 1000, 0.44 above.
double schiller_naumann_cd(double re);

/// Wen-Yu branch of Gidaspow (vertical-powder-dryer eq. 3, eps >= 0.8 line, with eq. 4-5):
///   beta = 3/4 Cd eps (1-eps) rho |u| / d * eps^-2.65, Re = eps rho |u| d / mu.
double wen_yu_beta(double eps, double mu, double rho, double speed, double d);

/// Gidaspow (1994): Ergun below eps = 0.8, Wen-Yu above (vertical-powder-dryer eq. 3).
inline double gidaspow_beta(double eps, double mu, double rho, double speed, double d) {
  return eps < 0.8 ? ergun_beta(eps, mu, rho, speed, d) : wen_yu_beta(eps, mu, rho, speed, d);
}

}  // namespace kiln::fluid
