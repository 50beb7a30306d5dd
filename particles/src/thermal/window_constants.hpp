#pragma once
// Reduces the gas sample of each particle to the constants its balance needs over one window:
// properties at the film temperature (T_p + T_g)/2, Re, Nu, Sh, h A and the film conductance.
#include <span>

#include "thermal/gas_sample.hpp"
#include "thermal/particle_arrays.hpp"
#include "thermal/thermal_models.hpp"

namespace kiln::particles {

void fill_window_constants(const ThermalModels& models, const ParticleConstants& constants,
                           std::span<const double> particle_temperature_K, std::span<const GasSample> gas,
                           std::span<const double> external_heat_W, WindowConstants& window);

}  // namespace kiln::particles
