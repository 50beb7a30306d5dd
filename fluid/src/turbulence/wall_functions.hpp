#pragma once
// Standard wall functions (Launder & Spalding, Comput. Methods Appl. Mech. Eng. 3 (1974) 269,
// eq. 2.12-2.15): the first cell centre at y_p from the wall sits in the log layer
//   U+ = ln(E y*) / kappa,  kappa = 0.41, E = 9.8,  y* = rho C_mu^1/4 k_P^1/2 y_p / mu,
// with the friction velocity taken from the cell's k (u* = C_mu^1/4 k^1/2, equilibrium of
// production and dissipation), so that a cell with no flow past it still has a finite shear:
//   tau_w = rho u* kappa U_P / ln(E y*)                      (the wall shear, through mu_wall)
//   P_k   = tau_w^2 / (kappa rho u* y_p)                     (production in the wall cell: tau_w dU/dy
//                                                             of the log law; Fluent theory guide,
//                                                             "standard wall functions")
//   eps_P = u*^3 / (kappa y_p) = C_mu^3/4 k^3/2 / (kappa y_p)  (dissipation, fixed in the cell)
// Below y*_lam = 11.225 (where ln(E y)/kappa = y) the cell lies in the viscous sublayer: the shear is
// laminar, tau_w = mu U_P / y_p, and the production there is left out (OpenFOAM's
// nutkWallFunction / kqRWallFunction / epsilonWallFunction without the low-Re blending); epsilon
// keeps the log-law form, which is finite and continuous in y*.
#include <cmath>

namespace kiln::fluid::wall_functions {

inline constexpr double kappa = 0.41;
inline constexpr double E = 9.8;
/// y* where the viscous sublayer's u+ = y+ meets the log law ln(E y+)/kappa (= 11.225...).
double laminar_limit();

struct WallCell {
  double mu_wall_Pa_s = 0.0;      // tau_w = mu_wall U_P / y_p
  double production_W_m3 = 0.0;   // P_k in the wall cell
  double epsilon_m2_s3 = 0.0;     // epsilon fixed in the wall cell
  double y_star = 0.0;            // rho u* y_p / mu
};

/// The wall cell of density rho, molecular viscosity mu, turbulent kinetic energy k and tangential
/// speed (relative to the wall) U_P, its centre y_p from the wall; c_mu the closure's constant.
WallCell log_law_cell(double rho, double mu, double k, double y_p, double speed, double c_mu);

}  // namespace kiln::fluid::wall_functions
