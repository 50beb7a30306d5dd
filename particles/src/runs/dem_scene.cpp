#include "runs/dem_scene.hpp"

#include "cohesion/registry.hpp"
#include "contact/registry.hpp"
#include "contact_heat/registry.hpp"
#include "kiln/scene/quantities.hpp"
#include <spdlog/spdlog.h>
#include "walls/registry.hpp"

namespace kiln::particles::dem {

std::vector<std::size_t> DemScene::insert(double t, double dt) {
  std::vector<std::size_t> added;
  for (auto& ins : inserters) {
    auto a = ins->insert(*system, t, dt);
    added.insert(added.end(), a.begin(), a.end());
  }
  return added;
}

std::unique_ptr<contact_heat::ContactHeatModel> contact_heat_from_scene(const SceneFile& scene, double pair_modulus_Pa,
                                                                        double wall_modulus_Pa) {
  auto heat = select<contact_heat::ContactHeatModel>(contact_heat::contact_heat_models(), "contact_heat",
                                                     scene.table("contact_heat"));
  if (!scene.has("material")) scene.root().fail("contact_heat", "contact heat needs a [material] table");
  const auto m = scene.table("material");
  contact_heat::HeatMaterial hm;
  hm.density_kg_per_m3 = m.number("dry_density_kg_per_m3", Range::left_open(0.0, quantity::dry_density_kg_per_m3.hi));
  hm.conductivity_W_per_mK = m.number("solid_conductivity_W_per_mK", Range::positive());
  hm.heat_capacity_J_per_kgK = m.number("solid_heat_capacity_J_per_kgK", Range::positive());
  hm.pair_modulus_Pa = pair_modulus_Pa;
  hm.wall_modulus_Pa = wall_modulus_Pa;
  try {
    heat->configure(hm);
  } catch (const std::invalid_argument& e) {
    scene.table("contact_heat").fail(e.what());
  }
  return heat;
}

void DemScene::freeze_if_due() {
  if (!frozen_after_s || system->frozen() || system->time() < *frozen_after_s - 0.5 * system->settings().time_step_s)
    return;
  system->freeze();
  spdlog::info("dem: motion frozen at t = {:.6g} s ([dem] frozen_after_s); contact heat goes on", system->time());
}

void set_bridge_liquid(DemSystem& sys, const ThermalCore& thermal, std::size_t i) {
  if (sys.arrays().liquid) sys.set_surface_water(i, thermal.surface_water_kg(i));
}

DemScene build_dem_scene(const SceneFile& scene) {
  DemScene d;
  const auto dem_table = scene.table("dem");
  auto settings = DemSettings::from_scene(dem_table);
  d.restart_interval_s = dem_table.number_or("restart_interval_s", 0.0, quantity::time_s);
  const bool output_contacts = dem_table.boolean_or("output_contacts", false);
  if (dem_table.has("frozen_after_s")) d.frozen_after_s = dem_table.number("frozen_after_s", Range::closed(0.0, 1e9));
  if (dem_table.has("restart_from")) {
    std::filesystem::path p = dem_table.string("restart_from");
    if (p.is_relative()) p = scene.directory() / p;
    d.restart_from = p.string();
  }
  auto contact = select<contact::ContactModel>(contact::contact_models(), "contact", scene.table("contact"));
  auto walls = walls::walls_from_scene(scene);
  std::unique_ptr<contact_heat::ContactHeatModel> heat;
  const bool has_material = scene.has("material");
  if (has_material) {
    const auto m = scene.table("material");
    d.density_kg_per_m3 = m.number("dry_density_kg_per_m3", Range::left_open(0.0, quantity::dry_density_kg_per_m3.hi));
  }
  if (scene.has("contact_heat")) {
    heat = contact_heat_from_scene(scene, contact->pair_modulus_Pa(), contact->wall_modulus_Pa());
    d.heat_capacity_J_per_kgK = scene.table("material").number("solid_heat_capacity_J_per_kgK", Range::positive());
  }
  if (scene.has("insertion")) {
    if (!has_material) scene.root().fail("insertion", "insertion needs [material] dry_density_kg_per_m3");
    for (const auto& p : scene.root().tables("insertion")) {
      auto ins = select<insertion::Inserter>(insertion::insertion_types(), "insertion", p, "type");
      ins->set_density(d.density_kg_per_m3);
      d.inserters.push_back(std::move(ins));
    }
  }
  d.outlets = outlets::outlets_from_scene(scene);
  d.system = std::make_unique<DemSystem>(settings, std::move(contact), std::move(walls), std::move(heat));
  if (output_contacts) d.system->set_contact_output(true);
  if (scene.has("cohesion")) {
    const auto table = scene.table("cohesion");
    auto model = select<cohesion::CohesionModel>(cohesion::cohesion_models(), "cohesion", table);
    if (model->liquid().from_surface_water && !scene.has("drying"))
      table.fail("liquid", "\"surface_water\" bridges hold the particles' surface water: it needs [drying] (or "
                           "liquid = \"fixed\" with liquid_volume_percent)");
    d.system->set_cohesion(std::move(model));
  }
  for (const auto& ins : d.inserters) ins->check_walls(d.system->walls());
  return d;
}

}  // namespace kiln::particles::dem
