#include "thermal/range_warnings.hpp"

#include <cmath>
#include <spdlog/spdlog.h>

#include "kiln/properties/water.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

namespace {
constexpr double freezing_K = 273.15;
}

double pore_water_kg(const Material& material, double d) {
  return material.porosity * (constants::pi / 6.0 * std::pow(d, 3)) * water::saturated_liquid_density(293.15);
}

void RangeWarnings::check(const ParticleView& p, double t) {
  if (p.moisture_kg.empty()) return;  // no drying model: no water
  if (!cold_particle_ || !cold_gas_) check_frozen(p, t);
  if (!beyond_pores_ && !material_.is_droplet()) check_pores(p, t);
}

void RangeWarnings::check_frozen(const ParticleView& p, double t) {
  for (std::size_t i = 0; i < p.moisture_kg.size(); ++i) {
    if (p.moisture_kg[i] <= 0.0 || (p.evaporated && p.evaporated(i))) continue;
    if (!cold_particle_ && p.temperature_K[i] < freezing_K) {
      cold_particle_ = true;
      spdlog::warn("particle {} holds liquid water at {:.2f} K at t = {:.6g} s, below 273.15 K: kiln has no ice "
                   "model, so its water stays liquid (supercooled) and evaporates as liquid water (warned once per "
                   "run)", i, p.temperature_K[i], t);
    }
    if (!cold_gas_ && i < p.gas_temperature_K.size() && p.gas_temperature_K[i] < freezing_K) {
      cold_gas_ = true;
      spdlog::warn("the gas around particle {}, which holds liquid water, is at {:.2f} K at t = {:.6g} s, below "
                   "273.15 K: kiln has no ice model, so the water stays liquid (supercooled) however cold the gas "
                   "(warned once per run)", i, p.gas_temperature_K[i], t);
    }
  }
}

void RangeWarnings::check_pores(const ParticleView& p, double t) {
  for (std::size_t i = 0; i < p.moisture_kg.size(); ++i) {
    const double pores = pore_water_kg(material_, p.diameter_m[i]);
    if (p.moisture_kg[i] <= pores * (1 + 1e-9)) continue;
    beyond_pores_ = true;
    const double dry = p.dry_mass_kg[i];
    spdlog::warn("particle {} holds {:.4g} kg/kg of water (dry basis) at t = {:.6g} s, more than its pores take "
                 "({:.4g} kg/kg at [material] porosity = {:.3g}): vapour condenses from a gas above saturation at its "
                 "surface; kiln keeps the excess as a surface film on a particle of the same diameter, which "
                 "evaporates first (warned once per run)", i, p.moisture_kg[i] / dry, t, pores / dry,
                 material_.porosity);
    return;
  }
}

}  // namespace kiln::particles
