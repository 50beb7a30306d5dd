#pragma once
// Physical constants in SI units (CODATA 2018 and IAPWS-95 values).
namespace kiln::constants {

inline constexpr double gas_constant = 8.314462618;         // J/(mol K)
inline constexpr double molar_mass_water = 0.018015268;     // kg/mol (IAPWS-95)
inline constexpr double molar_mass_dry_air = 0.02896546;    // kg/mol (Lemmon et al. 2000)
inline constexpr double standard_pressure = 101325.0;       // Pa
inline constexpr double standard_gravity = 9.80665;         // m/s^2
inline constexpr double zero_celsius = 273.15;              // K
inline constexpr double pi = 3.14159265358979323846;
/// Reference temperature of all enthalpies (liquid water and solids have h = 0 here).
inline constexpr double enthalpy_reference_temperature = 298.15;  // K

}  // namespace kiln::constants
