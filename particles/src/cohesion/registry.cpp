// The only file to edit when a cohesion model is added.
#include "cohesion/registry.hpp"

#include "cohesion/liquid_bridge_models.hpp"

namespace kiln::particles::cohesion {

namespace {
constexpr std::string_view kBridgeKeys =
  "liquid = \"surface_water\" (the particles' own surface water, needs [drying]) | \"fixed\"; "
  "liquid_volume_percent [%] (fixed: V_lb = p/100 (4/3) pi R^3); bridged_water_fraction [-] (1, surface_water: "
  "the part of a bridged particle's surface water in its bridges, shared equally); surface_tension_N_per_m "
  "(0.0728); contact_angle_rad (0); liquid_viscosity_Pa_s (1.002e-3); liquid_density_kg_per_m3 (water at 20 C); "
  "min_separation_ratio (0.01: H_min of the viscous forces / viscous radius); min_volume_ratio (1e-5: V/R^3 "
  "below which a bridge ruptures)";
const ModelEntry<CohesionModel> kModels[] = {
    {"liquid_bridge_mikami",
     "Mikami, Kamiya & Horio 1998 capillary force (powder-dryer seed eq. 10-16, particle-particle and "
     "particle-wall), viscous forces seed eq. 17-18 (Goldman, Cox & Brenner 1967), rupture distance eq. 19 "
     "(Lian et al. 1993)",
     kBridgeKeys,
     "model = \"liquid_bridge_mikami\"\nliquid = \"fixed\"\nliquid_volume_percent = 0.1\ncontact_angle_rad = 0.5236",
     make<LiquidBridgeMikami, CohesionModel>},
    {"liquid_bridge_willett",
     "Willett, Adams, Johnson & Seville 2000 closed form for equal and unequal spheres, "
     "F = 2 pi R gamma cos(theta) / (1 + 2.1 S+ + 10 S+^2), S+ = S/2 sqrt(R/V); viscous forces and rupture "
     "distance as liquid_bridge_mikami",
     kBridgeKeys,
     "model = \"liquid_bridge_willett\"\nliquid = \"fixed\"\nliquid_volume_percent = 0.1",
     make<LiquidBridgeWillett, CohesionModel>},
};
}  // namespace

std::span<const ModelEntry<CohesionModel>> cohesion_models() { return kModels; }

}  // namespace kiln::particles::cohesion
