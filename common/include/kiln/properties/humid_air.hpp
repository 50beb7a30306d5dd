#pragma once
// Humid air as an ideal mixture of dry air and water vapour, described by temperature, pressure and
// the vapour mass fraction Y_v (kg vapour per kg humid gas), the quantity the fluid transports.
namespace kiln::humid_air {

/// Partial pressure of vapour [Pa] for total pressure p [Pa] and vapour mass fraction Y_v.
double vapour_partial_pressure(double pressure_Pa, double vapour_mass_fraction);
/// Vapour mass fraction for total pressure p and vapour partial pressure p_v (both Pa).
double vapour_mass_fraction(double pressure_Pa, double vapour_partial_pressure_Pa);
/// Vapour mass fraction at a relative humidity (0..1, relative to p_sat(T)).
double vapour_mass_fraction_at(double temperature_K, double pressure_Pa, double relative_humidity);
/// Relative humidity p_v / p_sat(T); above 1 the gas is supersaturated.
double relative_humidity(double temperature_K, double pressure_Pa, double vapour_mass_fraction);
/// Molar mass of the mixture [kg/mol].
double molar_mass(double vapour_mass_fraction);
/// Density [kg/m^3] of the ideal mixture.
double density(double temperature_K, double pressure_Pa, double vapour_mass_fraction);
/// Isobaric specific heat [J/(kg K)] of the mixture (mass weighted).
double heat_capacity(double temperature_K, double vapour_mass_fraction);

}  // namespace kiln::humid_air
