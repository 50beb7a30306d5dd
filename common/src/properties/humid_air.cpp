#include "kiln/properties/humid_air.hpp"

#include <algorithm>

#include "kiln/properties/air.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::humid_air {

namespace {
constexpr double Mw = constants::molar_mass_water;
constexpr double Ma = constants::molar_mass_dry_air;
}  // namespace

double molar_mass(double Y) { return 1.0 / (Y / Mw + (1.0 - Y) / Ma); }

double vapour_partial_pressure(double p, double Y) {
  const double mole_fraction = (Y / Mw) * molar_mass(Y);
  return mole_fraction * p;
}

double vapour_mass_fraction(double p, double pv) {
  const double x = std::clamp(pv / p, 0.0, 1.0);  // mole fraction of vapour
  return x * Mw / (x * Mw + (1.0 - x) * Ma);
}

double vapour_mass_fraction_at(double T, double p, double rh) {
  return vapour_mass_fraction(p, rh * water::saturation_pressure(T));
}

double relative_humidity(double T, double p, double Y) {
  return vapour_partial_pressure(p, Y) / water::saturation_pressure(T);
}

double density(double T, double p, double Y) { return p * molar_mass(Y) / (constants::gas_constant * T); }

double heat_capacity(double T, double Y) {
  return (1.0 - Y) * air::heat_capacity(T) + Y * water::vapour_heat_capacity;
}

}  // namespace kiln::humid_air
