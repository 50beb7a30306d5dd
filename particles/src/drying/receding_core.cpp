#include "drying/receding_core.hpp"

#include "drying/evaporation.hpp"
#include "kiln/properties/water.hpp"

namespace kiln::particles {

RecedingCore::RecedingCore(const Params& p)
    : porosity_(p.number("crust_porosity", Range::left_open(0.0, 1.0))),
      tortuosity_(p.number_or("crust_tortuosity", 2.0, Range::at_least(1.0))) {}

void RecedingCore::evaporation_rates(std::span<const DryingPoint> points, std::span<double> rate) const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    if (p.dry) {
      rate[i] = dry_particle_rate(p);
    } else if (is_condensing(p)) {
      rate[i] = wet_surface_rate(p);
    } else if (p.moisture_kg <= 0.0) {
      rate[i] = 0.0;
    } else if (p.moisture_kg >= p.critical_moisture_kg) {
      rate[i] = wet_surface_rate(p);
    } else {
      const double d_eff = diffusivity_factor() * p.vapour_diffusivity_m2_per_s;
      const double d_core = evaporation::core_diameter(p.diameter_m, p.moisture_kg, p.critical_moisture_kg);
      const double g_crust = evaporation::crust_conductance(d_eff, p.pressure_Pa, p.temperature_K, d_core, p.diameter_m);
      const double driving = evaporation::log_driving_force(p.log_gas_air_pressure, p.pressure_Pa,
                                                            water::saturation_pressure(p.temperature_K));
      rate[i] = driving / (1.0 / p.film_conductance_kg_per_s + 1.0 / g_crust);
    }
  }
}

}  // namespace kiln::particles
