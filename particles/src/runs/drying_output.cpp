#include "runs/drying_output.hpp"

#include <array>
#include <string>
#include <vector>

namespace kiln::particles {

DryingOutputSettings DryingOutputSettings::from_scene(const SceneFile& scene) {
  DryingOutputSettings s;
  if (auto t = scene.optional_table("particle_output")) {
    s.particle_series = t->boolean_or("particle_series", true);
    s.stride = static_cast<std::size_t>(t->integer_or("particle_stride", 1, Range::at_least(1)));
    t->reject_unread_keys();
  }
  return s;
}

DryingOutput::DryingOutput(const std::filesystem::path& dir, const ThermalCore& core, DryingOutputSettings settings)
    : series_(dir, core, settings.particle_series, settings.stride),
      summary_(dir),
      ledger_(dir / "ledger.csv",
              std::vector<std::string>{"time_s", "particle_enthalpy_change_J", "heat_from_gas_J", "external_heat_J",
                                       "vapour_enthalpy_J", "energy_residual_J", "water_lost_kg", "vapour_released_kg",
                                       "water_residual_kg"}) {}

void DryingOutput::write(double t, const ThermalCore& core, const GasSample& gas, double evaporated_kg, double interval,
                         const ThermalLedger& ledger) {
  summary_.write(t, core, gas, evaporated_kg, interval);
  const auto c = ledger.close(core);
  const std::array<double, 9> books{t, c.energy_change_J, ledger.heat_from_gas_J(), ledger.external_heat_J(),
                                    ledger.vapour_enthalpy_J(), c.energy_change_J - c.energy_exchanged_J,
                                    c.water_change_kg, c.water_evaporated_kg, c.water_change_kg - c.water_evaporated_kg};
  ledger_.write_row(books);
  series_.write(t, core, gas);
}

}  // namespace kiln::particles
