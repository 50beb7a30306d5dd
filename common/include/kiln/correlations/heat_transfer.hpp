#pragma once
// Gas-particle heat transfer correlations, Nu(Re, Pr, eps), and by the Chilton-Colburn analogy
// (Pr -> Sc) the Sherwood numbers of vapour transfer (docs/developing.md, "Adding a heat-transfer
// correlation"). kiln-particles selects them by name in [heat_transfer] and [mass_transfer]
// (particles/src/heat/registry.cpp). Re = rho_g d |u_g - u_p| / mu_g on the interstitial slip;
// eps is the gas volume fraction around the particle (1 for a single particle).

namespace kiln::heat_transfer {

/// Ranz & Marshall (1952), Chem. Eng. Prog. 48: Nu = 2 + 0.6 Re^1/2 Pr^1/3 (Li-Mason eq. 9 and,
/// with Sc, eq. 32). Measured on evaporating drops, Re < 200; Nu -> 2 (conduction) as Re -> 0.
[[nodiscard]] double ranz_marshall_number(double reynolds, double prandtl_or_schmidt);

/// Li & Mason (2002), Drying Technology 20(2) 255, eqs. 12-14 (li-mason-2002-dem-air-drying.txt):
/// Ranz-Marshall modified for high Re and for neighbouring particles through eps^n:
///   Re <= 200:        Nu = 2 + 0.6 eps^n Re^1/2 Pr^1/3
///   200 < Re <= 1500: Nu = 2 + 0.5 eps^n Re^1/2 Pr^1/3 + 0.02 eps^n Re^0.8 Pr^1/3
///   Re > 1500:        Nu = 2 + 4.5e-5 eps^n Re^1.8
/// Fitted on 3 mm polyethylene pellets with n = 3.5 (dilute pneumatic conveying).
[[nodiscard]] double li_mason_number(double reynolds, double prandtl_or_schmidt, double porosity,
                                     double voidage_exponent);

/// Gunn (1978), Int. J. Heat Mass Transfer 21, 467, eq. 21, for fixed and fluidised beds
/// (0.35 <= eps <= 1, Re up to 1e5):
///   Nu = (7 - 10 eps + 5 eps^2)(1 + 0.7 Re_s^0.2 Pr^1/3) + (1.33 - 2.4 eps + 1.2 eps^2) Re_s^0.7 Pr^1/3
/// where Gunn's Re_s uses the superficial slip velocity, Re_s = eps * Re (interstitial). At eps = 1
/// and Re = 0 it gives Nu = 2.
[[nodiscard]] double gunn_number(double interstitial_reynolds, double prandtl_or_schmidt, double porosity);

}  // namespace kiln::heat_transfer
