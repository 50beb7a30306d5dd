#pragma once
// Drying models: how fast a particle loses (or gains) water for given state and gas.
// Selected by [drying] model = "none" | "constant_rate" | "receding_core" (drying/registry.cpp);
// without a [drying] table (or with "none") nothing about moisture is allocated or computed.
#include <memory>
#include <span>

#include "kiln/bridge/fields.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::particles {

/// One particle as the drying model sees it during one right-hand-side evaluation.
struct DryingPoint {
  double temperature_K = 0;           // uniform particle temperature (Biot << 1, Li-Mason eq. 15)
  double moisture_kg = 0;             // liquid water in the particle
  double critical_moisture_kg = 0;    // moisture at which the dry crust starts to form
  double diameter_m = 0;
  double pressure_Pa = 0;
  double log_gas_air_pressure = 0;    // ln(p - p_v,gas)
  double film_conductance_kg_per_s = 0;
  double vapour_diffusivity_m2_per_s = 0;  // free-gas D_v near the particle (window start)
  /// The particle has dried out (a discrete state set at dry-out and cleared when condensation
  /// wets it again): only condensation can change its water. While it is not dry, rates stay
  /// smooth in the moisture, also for the trial states of an implicit solver below zero.
  bool dry = false;
};

class DryingModel {
 public:
  virtual ~DryingModel() = default;
  /// Evaporation rate of every point [kg/s]; negative values are condensation.
  virtual void evaporation_rates(std::span<const DryingPoint> points, std::span<double> rate_kg_per_s) const = 0;
  /// True when the model has a falling-rate regime below the critical moisture.
  [[nodiscard]] virtual bool has_falling_rate() const = 0;
  /// What a coupled run exchanges for it: the evaporated water and its enthalpy to the gas, from the
  /// gas velocity (film), temperature, pressure (101325 Pa if absent) and vapour mass fraction.
  [[nodiscard]] virtual bridge::FieldUse exchanged_fields() const;
};

/// Rate of a surface that holds liquid water at the particle temperature (film only). Also the
/// rate when the gas is supersaturated at the surface: condensation wets the outer surface first,
/// so it is limited by the film whatever the crust (this is not clamped to zero).
double wet_surface_rate(const DryingPoint& point);
/// True when vapour would condense on the particle (p_v,gas > p_sat(T)).
bool is_condensing(const DryingPoint& point);
/// Rate of a dried-out particle: condensation only (negative or zero).
double dry_particle_rate(const DryingPoint& point);

std::span<const ModelEntry<DryingModel>> drying_models();

}  // namespace kiln::particles
