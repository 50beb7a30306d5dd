#include "thermal/window_constants.hpp"

#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

namespace {

void resize_all(WindowConstants& w, std::size_t n) {
  for (auto* v : {&w.gas_temperature_K, &w.pressure_Pa, &w.log_gas_air_pressure, &w.heat_conductance_W_per_K,
                  &w.film_conductance_kg_per_s, &w.vapour_diffusivity_m2_per_s, &w.external_heat_W,
                  &w.reynolds_per_m, &w.prandtl, &w.schmidt, &w.porosity, &w.gas_conductivity,
                  &w.film_temperature_K})
    v->assign(n, 0.0);
}

// No gas around the particles (DEM without fluid): no convection, no evaporation.
void fill_without_gas(WindowConstants& w, std::span<const double> T) {
  for (std::size_t i = 0; i < T.size(); ++i) {
    w.gas_temperature_K[i] = T[i];
    w.pressure_Pa[i] = constants::standard_pressure;
    w.log_gas_air_pressure[i] = std::log(constants::standard_pressure);
    w.film_temperature_K[i] = T[i];
    w.porosity[i] = 1.0;
  }
}

}  // namespace

void fill_window_constants(const ThermalModels& models, const ParticleConstants& constants,
                           std::span<const double> T_particle, std::span<const GasSample> gas,
                           std::span<const double> external_heat_W, WindowConstants& w) {
  const std::size_t n = T_particle.size();
  resize_all(w, n);
  for (std::size_t i = 0; i < external_heat_W.size() && i < n; ++i) w.external_heat_W[i] = external_heat_W[i];
  if (gas.empty()) {
    fill_without_gas(w, T_particle);
    return;
  }
  const bool drying = models.drying != nullptr;
#pragma omp parallel for schedule(static) if (n > 512)
  for (std::size_t i = 0; i < n; ++i) {
    const GasSample& g = gas[i];
    const double T_film = 0.5 * (T_particle[i] + g.temperature_K);
    const double Y = g.vapour_mass_fraction;
    const double rho = humid_air::density(T_film, g.pressure_Pa, Y);
    const double mu = air::viscosity(T_film);
    const double k = air::conductivity(T_film);
    const double d = constants.diameter_m[i];
    w.gas_temperature_K[i] = g.temperature_K;
    w.pressure_Pa[i] = g.pressure_Pa;
    w.film_temperature_K[i] = T_film;
    w.porosity[i] = g.porosity;
    w.gas_conductivity[i] = k;
    w.reynolds_per_m[i] = rho * g.slip_speed_m_per_s / mu;
    w.prandtl[i] = humid_air::heat_capacity(T_film, Y) * mu / k;
    const double re = w.reynolds_per_m[i] * d;
    if (models.heat_transfer)
      w.heat_conductance_W_per_K[i] = constants::pi * d * k * models.heat_transfer->number(re, w.prandtl[i], g.porosity);
    if (!drying) continue;
    const double D = models.vapour_diffusivity->diffusivity(T_film, g.pressure_Pa);
    const double p_vapour = humid_air::vapour_partial_pressure(g.pressure_Pa, Y);
    w.vapour_diffusivity_m2_per_s[i] = D;
    w.schmidt[i] = mu / (rho * D);
    w.log_gas_air_pressure[i] = std::log(std::fmax(g.pressure_Pa - p_vapour, 1e-9 * g.pressure_Pa));
    const double sh = models.mass_transfer->number(re, w.schmidt[i], g.porosity);
    w.film_conductance_kg_per_s[i] = evaporation::film_conductance(d, sh, D, g.pressure_Pa, T_film);
  }
}

}  // namespace kiln::particles
