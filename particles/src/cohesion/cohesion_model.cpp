#include "cohesion/cohesion_model.hpp"

#include <cmath>
#include <limits>

#include "cohesion/liquid_bridge.hpp"
#include "kiln/properties/water.hpp"

namespace kiln::particles::cohesion {

BridgeLiquid BridgeLiquid::from_scene(const Params& p) {
  BridgeLiquid l;
  l.surface_tension_N_per_m = p.number_or("surface_tension_N_per_m", l.surface_tension_N_per_m, Range::positive());
  l.contact_angle_rad = p.number_or("contact_angle_rad", 0.0, Range::right_open(0.0, 0.5 * M_PI));
  l.viscosity_Pa_s = p.number_or("liquid_viscosity_Pa_s", l.viscosity_Pa_s, Range::non_negative());
  l.density_kg_per_m3 =
      p.number_or("liquid_density_kg_per_m3", water::saturated_liquid_density(293.15), Range::positive());
  l.min_separation_ratio = p.number_or("min_separation_ratio", l.min_separation_ratio, Range::left_open(0.0, 1.0));
  l.min_volume_ratio = p.number_or("min_volume_ratio", l.min_volume_ratio, Range::open(0.0, 1.0));
  l.from_surface_water = p.choice("liquid", {"surface_water", "fixed"}) == "surface_water";
  if (l.from_surface_water) {
    l.bridged_water_fraction = p.number_or("bridged_water_fraction", 1.0, Range::left_open(0.0, 1.0));
  } else {
    l.volume_fraction = p.number("liquid_volume_percent", Range::left_open(0.0, 10.0)) / 100.0;
    if (l.volume_fraction * 4.0 / 3.0 * M_PI < l.min_volume_ratio)
      p.fail("liquid_volume_percent", "gives V/R^3 below min_volume_ratio: no bridge would form");
  }
  return l;
}

double CohesionModel::max_rupture_distance_m(double max_radius_m, double max_surface_water_kg) const {
  const double v = liquid_.from_surface_water
                       ? 2.0 * liquid_.bridged_water_fraction * max_surface_water_kg / liquid_.density_kg_per_m3
                       : liquid_.volume_fraction * 4.0 / 3.0 * M_PI * std::pow(max_radius_m, 3);
  return rupture_distance(v, liquid_.contact_angle_rad);
}

double CohesionModel::viscous_time_step_s(double radius_m, double mass_kg) const {
  if (liquid_.viscosity_Pa_s <= 0) return std::numeric_limits<double>::infinity();
  const double c_wall = viscous_normal_coefficient(liquid_.viscosity_Pa_s, radius_m,
                                                   liquid_.min_separation_ratio * radius_m);
  return 2.0 * mass_kg / c_wall;
}

}  // namespace kiln::particles::cohesion
