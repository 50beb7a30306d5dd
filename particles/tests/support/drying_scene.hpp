#pragma once
// Scene text for drying-core tests: a porous bead in hot air, with every knob a test turns.
#include <fmt/format.h>
#include <string>

#include "kiln/scene/scene_file.hpp"

namespace kiln::particles::testing {

struct DryingSceneOptions {
  double gas_temperature_K = 373.15;
  double relative_humidity = 0.0;
  double slip_speed_m_per_s = 1.0;
  double diameter_m = 3e-3;
  double dry_density = 1200.0;
  double solid_cp = 900.0;
  double porosity = 0.5;
  double critical_moisture = 0.12;
  std::string heat_transfer = "ranz_marshall";
  std::string drying = "receding_core";  // "" for no [drying] table
  double crust_porosity = 0.5;
  double crust_tortuosity = 3.0;
  std::string integrator = "model = \"cvode\"\nrtol = 1e-8";
};

inline std::string drying_scene_text(const DryingSceneOptions& o) {
  std::string text = fmt::format(R"(
[material]
dry_density_kg_per_m3 = {}
solid_heat_capacity_J_per_kgK = {}
porosity = {}
critical_moisture_dry_basis = {}

[heat_transfer]
model = "{}"

[integrator]
{}
)",
                                 o.dry_density, o.solid_cp, o.porosity, o.critical_moisture, o.heat_transfer,
                                 o.integrator);
  if (!o.drying.empty()) {
    text += fmt::format("\n[drying]\nmodel = \"{}\"\n", o.drying);
    if (o.drying == "receding_core")
      text += fmt::format("crust_porosity = {}\ncrust_tortuosity = {}\n", o.crust_porosity, o.crust_tortuosity);
  }
  return text;
}

inline SceneFile drying_scene(const DryingSceneOptions& o) { return SceneFile::parse(drying_scene_text(o), "test.toml"); }

}  // namespace kiln::particles::testing
