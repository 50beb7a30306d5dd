#pragma once
// Per-particle data of the thermal core as structure of arrays, in particle order.
#include <cstddef>
#include <vector>

namespace kiln::particles {

/// Fixed while a particle exists.
struct ParticleConstants {
  std::vector<double> dry_mass_kg;
  std::vector<double> diameter_m;            // envelope diameter (droplets: updated from the liquid mass)
  std::vector<double> critical_moisture_kg;  // dry mass x critical moisture (dry basis)
  std::vector<double> moisture_scale_kg;     // scale of the moisture state (tolerances, dry-out threshold)
};

/// Fixed over one window: the gas around each particle reduced to what the right-hand side needs.
struct WindowConstants {
  std::vector<double> gas_temperature_K;
  std::vector<double> pressure_Pa;
  std::vector<double> log_gas_air_pressure;       // ln(p - p_v,gas)
  std::vector<double> heat_conductance_W_per_K;   // h A
  std::vector<double> film_conductance_kg_per_s;  // G_f of the vapour film
  std::vector<double> vapour_diffusivity_m2_per_s;
  std::vector<double> external_heat_W;
  // Droplets only (their diameter changes inside a window): what rebuilds hA and G_f from d.
  std::vector<double> reynolds_per_m;  // Re / d
  std::vector<double> prandtl, schmidt, porosity, gas_conductivity, film_temperature_K;
};

}  // namespace kiln::particles
