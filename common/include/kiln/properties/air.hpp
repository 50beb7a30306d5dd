#pragma once
// Dry air at low pressure. Sutherland forms whose constants were fitted to the Lemmon & Jacobsen
// (2004) transport equations and the Lemmon et al. (2000) air equation of state (as implemented in
// python3-iapws, iapws.humidAir.Air) over 250-650 K: viscosity within 0.33 %, conductivity within
// 0.71 %, heat capacity within 0.03 % (common/tests/properties/air_test.cpp checks 273-600 K).
namespace kiln::air {

/// The temperatures the fits were made over [K]: outside them the properties are extrapolated.
inline constexpr double fitted_min_temperature = 250.0, fitted_max_temperature = 650.0;

/// Dynamic viscosity [Pa s], Sutherland's law mu0 (T/T0)^1.5 (T0+S)/(T+S), T0 = 273.15 K.
double viscosity(double temperature_K);
/// Thermal conductivity [W/(m K)], Sutherland form with its own constants.
double conductivity(double temperature_K);
/// Isobaric specific heat [J/(kg K)], cubic in T.
double heat_capacity(double temperature_K);

}  // namespace kiln::air
