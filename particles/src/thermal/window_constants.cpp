#include "thermal/window_constants.hpp"

#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

namespace {

using W = WindowConstants;

void resize_all(const ThermalModels& models, WindowConstants& w, std::size_t n) {
  for (const auto& [name, column] : window_columns(models)) (w.*column).assign(n, 0.0);
}

// No gas around the particles (DEM without fluid): no convection, no evaporation.
void fill_without_gas(const ThermalModels& models, WindowConstants& w, std::span<const double> T) {
  for (std::size_t i = 0; i < T.size(); ++i) {
    w.gas_temperature_K[i] = T[i];
    if (!models.drying) continue;
    w.pressure_Pa[i] = constants::standard_pressure;
    w.log_gas_air_pressure[i] = std::log(constants::standard_pressure);
    if (!models.material.is_droplet()) continue;
    w.film_temperature_K[i] = T[i];
    w.porosity[i] = 1.0;
  }
}

}  // namespace

std::vector<NamedColumn<WindowConstants>> window_columns(const ThermalModels& models) {
  std::vector<NamedColumn<W>> c{{"gas_temperature_K", &W::gas_temperature_K},
                                {"heat_conductance_W_per_K", &W::heat_conductance_W_per_K},
                                {"external_heat_W", &W::external_heat_W}};
  if (!models.drying) return c;
  c.insert(c.end(), {{"pressure_Pa", &W::pressure_Pa},
                     {"log_gas_air_pressure", &W::log_gas_air_pressure},
                     {"film_conductance_kg_per_s", &W::film_conductance_kg_per_s},
                     {"vapour_diffusivity_m2_per_s", &W::vapour_diffusivity_m2_per_s}});
  if (!models.material.is_droplet()) return c;
  c.insert(c.end(), {{"reynolds_per_m", &W::reynolds_per_m},
                     {"prandtl", &W::prandtl},
                     {"schmidt", &W::schmidt},
                     {"porosity", &W::porosity},
                     {"gas_conductivity", &W::gas_conductivity},
                     {"film_temperature_K", &W::film_temperature_K}});
  return c;
}

void fill_window_constants(const ThermalModels& models, const ParticleConstants& constants,
                           std::span<const double> T_particle, std::span<const GasSample> gas,
                           std::span<const double> external_heat_W, WindowConstants& w) {
  const std::size_t n = T_particle.size();
  resize_all(models, w, n);
  for (std::size_t i = 0; i < external_heat_W.size() && i < n; ++i) w.external_heat_W[i] = external_heat_W[i];
  if (gas.empty()) {
    fill_without_gas(models, w, T_particle);
    return;
  }
  const bool drying = models.drying != nullptr, droplets = models.material.is_droplet();
#pragma omp parallel for schedule(static) if (n > 512)
  for (std::size_t i = 0; i < n; ++i) {
    const GasSample& g = gas[i];
    const double T_film = 0.5 * (T_particle[i] + g.temperature_K);
    const double Y = g.vapour_mass_fraction;
    const double rho = humid_air::density(T_film, g.pressure_Pa, Y);
    const double mu = air::viscosity(T_film);
    const double k = air::conductivity(T_film);
    const double d = constants.diameter_m[i];
    const double reynolds_per_m = rho * g.slip_speed_m_per_s / mu;
    const double prandtl = humid_air::heat_capacity(T_film, Y) * mu / k;
    const double re = reynolds_per_m * d;
    w.gas_temperature_K[i] = g.temperature_K;
    if (models.heat_transfer)
      w.heat_conductance_W_per_K[i] = constants::pi * d * k * models.heat_transfer->number(re, prandtl, g.porosity);
    if (!drying) continue;
    const double D = models.vapour_diffusivity->diffusivity(T_film, g.pressure_Pa);
    const double p_vapour = humid_air::vapour_partial_pressure(g.pressure_Pa, Y);
    const double schmidt = mu / (rho * D);
    w.pressure_Pa[i] = g.pressure_Pa;
    w.vapour_diffusivity_m2_per_s[i] = D;
    w.log_gas_air_pressure[i] = std::log(std::fmax(g.pressure_Pa - p_vapour, 1e-9 * g.pressure_Pa));
    const double sh = models.mass_transfer->number(re, schmidt, g.porosity);
    w.film_conductance_kg_per_s[i] = evaporation::film_conductance(d, sh, D, g.pressure_Pa, T_film);
    if (!droplets) continue;
    w.reynolds_per_m[i] = reynolds_per_m;
    w.prandtl[i] = prandtl;
    w.schmidt[i] = schmidt;
    w.porosity[i] = g.porosity;
    w.gas_conductivity[i] = k;
    w.film_temperature_K[i] = T_film;
  }
}

}  // namespace kiln::particles
