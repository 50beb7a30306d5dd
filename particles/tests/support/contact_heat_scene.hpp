#pragma once
// The scene of the contact heat tests: a DEM without gravity (skin `skin_m`), glass-like beads of
// 2500 kg/m3 with the given conductivity and heat capacity, soft Hertz-Mindlin contacts, and the
// [contact_heat] table `heat` (its keys, model first) followed by `extra` (walls, ...).
#include <fmt/format.h>
#include <string>

namespace kiln::particles::testing {

inline std::string contact_heat_scene(const std::string& heat, double conductivity_W_per_mK,
                                      double heat_capacity_J_per_kgK, const std::string& skin_m = "0.0005",
                                      const std::string& extra = "") {
  return fmt::format(R"(
[dem]
time_step_s = 1e-5
neighbour_skin_m = {}
gravity_m_per_s2 = [0, 0, 0]
[material]
dry_density_kg_per_m3 = 2500
solid_conductivity_W_per_mK = {}
solid_heat_capacity_J_per_kgK = {}
[contact]
model = "hertz_mindlin"
youngs_modulus_Pa = 1e7
poisson_ratio = 0.3
restitution = 0.5
friction = 0.3
[contact_heat]
{}
{})",
                     skin_m, conductivity_W_per_mK, heat_capacity_J_per_kgK, heat, extra);
}

}  // namespace kiln::particles::testing
