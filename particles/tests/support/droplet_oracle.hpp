#pragma once
// The d^2 law of a pure water droplet at rest (Nu = Sh = 2) in air holding vapour at partial pressure
// p_v (Spalding, Some fundamentals of combustion, 1955; Turns, An Introduction to Combustion,
// eq. 3.58), with the properties at the film temperature (T_g + T_w)/2:
//   wet bulb:  k (T_g - T_w) = L(T_w) D c M_w ln[(p - p_v)/(p - p_sat(T_w))]
//   d^2(t) = d0^2 - K t,   K = 8 D c M_w ln[(p - p_v)/(p - p_sat(T_w))] / rho_l
// so a droplet started at T_w lives d0^2 / K.
#include <cmath>

#include "kiln/properties/air.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"
#include "support/bisect.hpp"

namespace kiln::particles::testing {

struct DSquaredLaw {
  double gas_temperature_K = 373.15;
  double pressure_Pa = 101325.0;
  double vapour_pressure_Pa = 0.0;  // of the gas far from the droplet

  [[nodiscard]] double film_temperature(double Tw) const { return 0.5 * (gas_temperature_K + Tw); }
  [[nodiscard]] double vapour_flux_factor(double Tw) const {  // D c M_w ln[(p - p_v)/(p - p_sat(T_w))]
    const double Tf = film_temperature(Tw), p = pressure_Pa;
    const double cM = p * constants::molar_mass_water / (constants::gas_constant * Tf);
    return fuller_diffusivity(Tf, p) * cM * std::log((p - vapour_pressure_Pa) / (p - water::saturation_pressure(Tw)));
  }
  [[nodiscard]] double wet_bulb_K() const {
    auto imbalance = [this](double Tw) {
      return air::conductivity(film_temperature(Tw)) * (gas_temperature_K - Tw) -
             water::latent_heat(Tw) * vapour_flux_factor(Tw);
    };
    return bisect(imbalance, 250.0, gas_temperature_K);
  }
  /// K [m2/s], with the model's droplet density rho_l(293.15 K).
  [[nodiscard]] double evaporation_constant_m2_per_s() const {
    return 8 * vapour_flux_factor(wet_bulb_K()) / water::saturated_liquid_density(293.15);
  }
  [[nodiscard]] double lifetime_s(double d0_m) const { return d0_m * d0_m / evaporation_constant_m2_per_s(); }
};

}  // namespace kiln::particles::testing
