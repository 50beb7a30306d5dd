#pragma once
// Per-particle data of the thermal core as structure of arrays, in particle order. An array a
// scene's models do not need stays empty (a heat-only scene holds no moisture or vapour array):
// window_columns() and the core's constant columns name the ones each model set fills.
#include <cstddef>
#include <string_view>
#include <utility>
#include <vector>

namespace kiln::particles {

/// Fixed while a particle exists.
struct ParticleConstants {
  std::vector<double> dry_mass_kg;
  std::vector<double> diameter_m;            // envelope diameter (droplets: updated from the liquid mass)
  // With a drying model only:
  std::vector<double> critical_moisture_kg;  // dry mass x critical moisture (dry basis)
  std::vector<double> moisture_scale_kg;     // scale of the moisture state (tolerances, dry-out threshold)
};

/// Fixed over one window: the gas around each particle reduced to what the right-hand side needs.
struct WindowConstants {
  // Always (heat balance):
  std::vector<double> gas_temperature_K;
  std::vector<double> heat_conductance_W_per_K;   // h A
  std::vector<double> external_heat_W;
  // With a drying model only (mass transfer):
  std::vector<double> pressure_Pa;
  std::vector<double> log_gas_air_pressure;       // ln(p - p_v,gas)
  std::vector<double> film_conductance_kg_per_s;  // G_f of the vapour film
  std::vector<double> vapour_diffusivity_m2_per_s;
  // Droplets only (their diameter changes inside a window): what rebuilds hA and G_f from d.
  std::vector<double> reynolds_per_m;  // Re / d
  std::vector<double> prandtl, schmidt, porosity, gas_conductivity, film_temperature_K;
};

/// A named array of a structure of arrays, as a member pointer (usable on const and mutable objects).
template <class Arrays>
using NamedColumn = std::pair<std::string_view, std::vector<double> Arrays::*>;

}  // namespace kiln::particles
