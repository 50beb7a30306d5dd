#pragma once
// Reduces the gas sample of each particle to the constants its balance needs over one window:
// properties at the film temperature (T_p + T_g)/2, Re, Nu, Sh, h A and the film conductance.
#include <span>
#include <vector>

#include "thermal/gas_sample.hpp"
#include "thermal/particle_arrays.hpp"
#include "thermal/thermal_models.hpp"

namespace kiln::particles {

/// The window arrays the models need: the heat ones always, the mass-transfer ones with a drying
/// model, the droplet ones for droplets. fill_window_constants sizes these and leaves the rest empty.
[[nodiscard]] std::vector<NamedColumn<WindowConstants>> window_columns(const ThermalModels& models);

void fill_window_constants(const ThermalModels& models, const ParticleConstants& constants,
                           std::span<const double> particle_temperature_K, std::span<const GasSample> gas,
                           std::span<const double> external_heat_W, WindowConstants& window);

}  // namespace kiln::particles
