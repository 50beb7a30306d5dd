#pragma once
// Builds a DEM run from a scene: [dem], [contact], [[walls]], optional [contact_heat], the
// [material] keys the DEM needs (dry_density_kg_per_m3; for contact heat also
// solid_conductivity_W_per_mK and solid_heat_capacity_J_per_kgK), [[insertion]] and [[outlets]].
#include <memory>
#include <optional>
#include <vector>

#include "dem/dem_system.hpp"
#include "insertion/insertion.hpp"
#include "kiln/scene/scene_file.hpp"
#include "outlets/outlet.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles::dem {

struct DemScene {
  std::unique_ptr<DemSystem> system;
  std::vector<std::unique_ptr<insertion::Inserter>> inserters;
  std::vector<outlets::Outlet> outlets;
  double density_kg_per_m3 = 0;        // dry particle density from [material]
  double heat_capacity_J_per_kgK = 0;  // for the standalone temperature update (contact heat)
  double restart_interval_s = 0;       // [dem] restart_interval_s (0: no restart files)
  std::string restart_from;            // [dem] restart_from (path, relative to the scene)
  std::optional<double> frozen_after_s;  // [dem] frozen_after_s: motion stops from then on

  /// Freezes the DEM once its time has reached frozen_after_s (call before each step).
  void freeze_if_due();
  /// Runs the inserters for [t, t + dt]; returns the external indices added.
  std::vector<std::size_t> insert(double t, double dt);
};

DemScene build_dem_scene(const SceneFile& scene);

/// [contact_heat] with the [material] keys it uses, configured; the moduli are the contact model's
/// E* (0: none, e.g. particles without DEM).
std::unique_ptr<contact_heat::ContactHeatModel> contact_heat_from_scene(const SceneFile& scene, double pair_modulus_Pa,
                                                                        double wall_modulus_Pa);

/// Hands particle i's surface water to its bridges (cohesion with liquid = "surface_water").
void set_bridge_liquid(DemSystem& sys, const ThermalCore& thermal, std::size_t i);

}  // namespace kiln::particles::dem
