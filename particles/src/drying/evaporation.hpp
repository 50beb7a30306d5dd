#pragma once
// Vapour transport from a wet particle, written in Stefan-flow form so that the external film and a
// dry crust combine in closed form as resistances in series.
//
// Evaporation rate W [kg/s] (positive: water leaves the particle) through a stagnant film or a
// porous shell with one diffusing species (Bird, Stewart & Lightfoot, Transport Phenomena, 2nd ed.,
// eq. 18.2-14 for the shell; Abuaf & Staub 1986 as given in Li-Mason 2002 eq. 29 for the crust):
//     W = G ln[(p - p_v,outer) / (p - p_v,inner)],   G = conductance [kg/s].
// Film around a sphere of diameter d:  G_f = pi d Sh D_v c M_w,     c = p / (R T_film)
// Crust between core d_i and surface d: G_c = 2 pi D_eff c M_w / (1/d_i - 1/d),  D_eff = (eps/tau) D_v
// In series: W = ln[(p - p_v,gas) / (p - p_sat(T))] / (1/G_f + 1/G_c).
// In the dilute limit ln[...] -> (p_v,s - p_v,g)/p and the film law becomes Li-Mason eq. 26-28 with
// T_s = T_g; eq. 31 (film and crust combined implicitly) becomes this closed form.
#include <cmath>

#include "kiln/units/constants.hpp"

namespace kiln::particles::evaporation {

/// G_f [kg/s] of the gas film around a particle.
inline double film_conductance(double diameter_m, double sherwood, double diffusivity_m2_per_s, double pressure_Pa,
                               double film_temperature_K) {
  const double molar_concentration = pressure_Pa / (constants::gas_constant * film_temperature_K);
  return constants::pi * diameter_m * sherwood * diffusivity_m2_per_s * molar_concentration *
         constants::molar_mass_water;
}

/// G_c [kg/s] of a dry crust between the wet core (d_i) and the particle surface (d).
inline double crust_conductance(double effective_diffusivity_m2_per_s, double pressure_Pa, double temperature_K,
                                double core_diameter_m, double particle_diameter_m) {
  const double molar_concentration = pressure_Pa / (constants::gas_constant * temperature_K);
  const double shape = 1.0 / core_diameter_m - 1.0 / particle_diameter_m;
  return 2.0 * constants::pi * effective_diffusivity_m2_per_s * molar_concentration * constants::molar_mass_water /
         shape;
}

/// Wet-core diameter from the remaining moisture: the core holds the critical moisture content
/// uniformly, so d_i = d (m / m_crit)^(1/3) (Li-Mason eq. 30 integrated).
inline double core_diameter(double particle_diameter_m, double moisture_kg, double critical_moisture_kg) {
  return particle_diameter_m * std::cbrt(moisture_kg / critical_moisture_kg);
}

/// ln[(p - p_v,gas) / (p - p_v,surface)]: the Stefan driving force (positive: evaporation).
inline double log_driving_force(double log_gas_air_pressure, double pressure_Pa, double surface_vapour_pressure_Pa) {
  // p_v,surface cannot exceed the total pressure: beyond boiling the surface holds p.
  const double air_at_surface = std::fmax(pressure_Pa - surface_vapour_pressure_Pa, 1e-9 * pressure_Pa);
  return log_gas_air_pressure - std::log(air_at_surface);
}

}  // namespace kiln::particles::evaporation
