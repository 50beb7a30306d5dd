#pragma once
// Scene parts for tests of hot walls: soft 4 mm beads (DEM step, Hertz-Mindlin contacts, a porous
// ceramic material), and 60 wet ones in a baffled drum (axis y) at 450 K turning at `omega` rad/s
// (0: static) that heats them through the contacts ([contact_heat] model = `contact_heat`:
// "wall_conduction" walls only, "chaudhuri" pairs too).
#include <fmt/format.h>
#include <string>

#include "support/dem_box_scene.hpp"

namespace kiln::particles::testing {

inline std::string soft_beads(double friction) {
  return fmt::format(R"(
[dem]
time_step_s = 2e-5
{}[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
solid_conductivity_W_per_mK = 0.5
porosity = 0.5
critical_moisture_dry_basis = 0.05
)",
                     soft_hertz_mindlin(0.5, friction));
}

inline std::string hot_drum_tables(double omega, const std::string& contact_heat = "wall_conduction") {
  return soft_beads(0.4) + fmt::format(R"(
[[walls]]
type = "drum"
base_m = [0.05, 0.0, 0.05]
axis = [0, 1, 0]
radius_m = 0.045
length_m = 0.03
angular_velocity_rad_per_s = {}
baffles = 4
baffle_height_m = 0.01
temperature_K = 450.0
conductivity_W_per_mK = 20.0
[[insertion]]
type = "pack"
count = 60
diameter_m = 4e-3
temperature_K = 300.0
moisture_dry_basis = 0.1
region = {{shape = "box", min_m = [0.03, 0.002, 0.02], max_m = [0.07, 0.028, 0.04]}}
[contact_heat]
model = "{}"
)",
                                       omega, contact_heat);
}

}  // namespace kiln::particles::testing
