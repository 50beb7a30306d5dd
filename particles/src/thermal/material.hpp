#pragma once
// Solid material of the particles ([material] in the scene).
#include "kiln/scene/params.hpp"

namespace kiln::particles {

struct Material {
  /// Dry particle (envelope) density: dry solid mass per particle volume [kg/m^3]. Zero means a pure
  /// liquid droplet without solids (its diameter follows the liquid volume).
  double dry_density_kg_per_m3 = 0;
  double solid_heat_capacity_J_per_kgK = 0;
  double solid_conductivity_W_per_mK = 0;
  /// Volume fraction of pores in the dry particle; bounds the moisture a particle can hold.
  double porosity = 0;
  /// Moisture (dry basis) below which the dry crust forms (falling-rate period starts).
  double critical_moisture_dry_basis = 0;

  [[nodiscard]] bool is_droplet() const noexcept { return dry_density_kg_per_m3 == 0.0; }
  static Material from_scene(const Params& p);
};

}  // namespace kiln::particles
