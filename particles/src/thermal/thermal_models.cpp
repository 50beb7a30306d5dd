#include "thermal/thermal_models.hpp"

#include <spdlog/spdlog.h>

#include "ode/cvode_integrator.hpp"

namespace kiln::particles {

namespace {

// [mass_transfer] may name its own correlation; otherwise the heat-transfer one is reused with Sc.
std::unique_ptr<TransferCorrelation> mass_transfer_model(const SceneFile& scene, ThermalModels& m) {
  auto table = scene.optional_table("mass_transfer");
  m.vapour_diffusivity = table ? &entry_named_or(vapour_diffusivity_laws(), "vapour diffusivity", *table,
                                                 "vapour_diffusivity", "fuller")
                               : &vapour_diffusivity_law("fuller");
  std::unique_ptr<TransferCorrelation> correlation;
  if (table) {
    if (table->has("model")) {
      correlation = select<TransferCorrelation>(transfer_correlations(), "mass transfer", *table);
    } else {
      table->reject_unread_keys();
    }
  }
  spdlog::info("vapour diffusivity: {} ({})", m.vapour_diffusivity->name, m.vapour_diffusivity->reference);
  if (!correlation) {
    if (!scene.has("heat_transfer"))
      scene.table("drying").fail("model", "a drying model needs [heat_transfer] or [mass_transfer] model = ...");
    const auto heat = scene.table("heat_transfer");
    correlation = entry_named(transfer_correlations(), "mass transfer", heat).create(heat);
    spdlog::info("mass transfer: same correlation as heat transfer (Chilton-Colburn analogy, Pr -> Sc)");
  }
  return correlation;
}

}  // namespace

ThermalModels ThermalModels::from_scene(const SceneFile& scene) {
  ThermalModels m;
  const auto material = scene.table("material");
  m.material = Material::from_scene(material);
  material.reject_unread_keys();
  if (auto t = scene.optional_table("heat_transfer"))
    m.heat_transfer = select<TransferCorrelation>(transfer_correlations(), "heat transfer", *t);
  if (auto t = scene.optional_table("drying")) m.drying = select<DryingModel>(drying_models(), "drying", *t);
  if (m.drying) {
    m.mass_transfer = mass_transfer_model(scene, m);
    if (m.material.is_droplet() && m.drying->has_falling_rate())
      scene.table("drying").fail("model", "a pure droplet (dry_density_kg_per_m3 = 0) has no crust; use constant_rate");
  } else if (scene.has("mass_transfer")) {
    scene.table("mass_transfer").fail("a [mass_transfer] table needs a [drying] model other than 'none'");
  }
  if (m.material.is_droplet() && !m.drying)
    material.fail("dry_density_kg_per_m3", "0 (a pure droplet) needs a [drying] model");
  if (auto t = scene.optional_table("integrator")) {
    m.batch_size = static_cast<std::size_t>(t->integer_or("batch_size", 32, Range::closed(1, 1 << 20)));
    m.integrator = select<IntegratorFactory>(integrators(), "integrator", *t);
  } else {
    m.integrator = std::make_unique<CvodeFactory>(CvodeSettings{});
    spdlog::info("integrator: cvode (default, rtol 1e-6)");
  }
  return m;
}

// The [heat_transfer] correlation gives h from the gas velocity (Re) and the gas temperature and
// pressure (film properties; 101325 Pa if absent): the heat the particles give the gas is its source.
bridge::FieldUse ThermalModels::exchanged_fields() const {
  using enum bridge::FieldId;
  bridge::FieldUse use;
  if (heat_transfer)
    use += {.writes = {heat_source}, .reads = {{gas_velocity}, {gas_temperature}, {gas_pressure, bridge::Need::optional}}};
  if (drying) use += drying->exchanged_fields();
  return use;
}

}  // namespace kiln::particles
