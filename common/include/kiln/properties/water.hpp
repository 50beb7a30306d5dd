#pragma once
// Water and steam at saturation, from the IAPWS Revised Supplementary Release on Saturation
// Properties of Ordinary Water Substance (1992), Wagner & Pruss, J. Phys. Chem. Ref. Data 22 (1993)
// 783. These auxiliary equations reproduce IAPWS-95 to 0.03 % in pressure from 273.16 K to the
// critical point (tested against python3-iapws in common/tests/properties/water_test.cpp).
namespace kiln::water {

inline constexpr double critical_temperature = 647.096;  // K
inline constexpr double critical_pressure = 22.064e6;    // Pa
inline constexpr double critical_density = 322.0;        // kg/m^3
inline constexpr double triple_point_temperature = 273.16;  // K
/// Specific heat of liquid water, taken constant so that liquid enthalpy is linear in T
/// (4181 J/(kg K) is the IAPWS-95 value at 300 K; it varies by 1 % from 280 K to 370 K).
inline constexpr double liquid_heat_capacity = 4181.0;  // J/(kg K)
/// Ideal-gas heat capacity of water vapour near 350 K (IAPWS-95 ideal part, 1.87 kJ/(kg K)).
inline constexpr double vapour_heat_capacity = 1870.0;  // J/(kg K)

/// Saturation pressure [Pa] (Wagner & Pruss 1993 eq. 2.5). Below the triple point the
/// equation is continued (sublimation is not modelled); above Tc it returns the critical pressure.
double saturation_pressure(double temperature_K);
/// d p_sat / dT [Pa/K], analytic derivative of the same equation.
double saturation_pressure_slope(double temperature_K);
/// Saturated liquid density [kg/m^3] (eq. 2.6).
double saturated_liquid_density(double temperature_K);
/// Saturated vapour density [kg/m^3] (eq. 2.7).
double saturated_vapour_density(double temperature_K);
/// Latent heat of vaporisation h'' - h' [J/kg], from the Clausius-Clapeyron equation
/// L = T (1/rho'' - 1/rho') dp_sat/dT, which the release uses to derive eqs. 2.11 and 2.12.
double latent_heat(double temperature_K);
/// latent_heat(T) from a table with cubic interpolation (0.25 K spacing, 200 K to 620 K; exact
/// formula outside): within 1e-9 relative of latent_heat, and without its twelve pow() calls, for
/// right-hand sides evaluated millions of times.
double latent_heat_tabulated(double temperature_K);
/// Temperature [K] at which p_sat equals the given pressure (inverse of saturation_pressure).
double saturation_temperature(double pressure_Pa);

}  // namespace kiln::water
