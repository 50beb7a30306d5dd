#include "drying/drying_model.hpp"

#include <cmath>

#include "drying/evaporation.hpp"
#include "kiln/properties/water.hpp"

namespace kiln::particles {

namespace {
double surface_driving(const DryingPoint& p) {
  return evaporation::log_driving_force(p.log_gas_air_pressure, p.pressure_Pa,
                                        water::saturation_pressure(p.temperature_K));
}
}  // namespace

double wet_surface_rate(const DryingPoint& p) { return p.film_conductance_kg_per_s * surface_driving(p); }

bool is_condensing(const DryingPoint& p) { return surface_driving(p) < 0.0; }

double dry_particle_rate(const DryingPoint& p) { return std::fmin(wet_surface_rate(p), 0.0); }

bridge::FieldUse DryingModel::exchanged_fields() const {
  using enum bridge::FieldId;
  return {.writes = {vapour_source, vapour_enthalpy_source},
          .reads = {{gas_velocity}, {gas_temperature}, {gas_pressure, bridge::Need::optional}, {vapour_mass_fraction}}};
}

}  // namespace kiln::particles
