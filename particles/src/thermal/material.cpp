#include "thermal/material.hpp"

#include "kiln/scene/quantities.hpp"

namespace kiln::particles {

Material Material::from_scene(const Params& p) {
  Material m;
  m.dry_density_kg_per_m3 = p.number("dry_density_kg_per_m3", quantity::dry_density_kg_per_m3);
  const Range solid_property = m.is_droplet() ? Range::non_negative() : Range::positive();
  m.solid_heat_capacity_J_per_kgK = p.number_or("solid_heat_capacity_J_per_kgK", 0.0, solid_property);
  m.solid_conductivity_W_per_mK = p.number_or("solid_conductivity_W_per_mK", 0.0, Range::non_negative());
  m.porosity = p.number_or("porosity", 0.0, Range::right_open(0.0, 1.0));
  m.critical_moisture_dry_basis = p.number_or("critical_moisture_dry_basis", 0.0, Range::non_negative());
  if (!m.is_droplet() && m.solid_heat_capacity_J_per_kgK <= 0)
    p.fail("solid_heat_capacity_J_per_kgK", "required (a number > 0) for particles with solids");
  return m;
}

}  // namespace kiln::particles
