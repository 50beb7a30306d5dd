#pragma once
// The per-particle heat and moisture core: temperature, moisture and (derived) wet-core diameter of
// every particle, integrated over one coupling window at a time with the gas around each particle
// held fixed for that window.
//
// Contract with the rest of the particle process (DEM, coupling, standalone runs):
//  - particles are appended and removed by index; the DEM keeps its arrays in the same order and
//    calls swap_remove(i) on both (the last particle moves into slot i);
//  - advance(t, dt, gas, external_heat_W) integrates [t, t+dt]: `gas` has one sample per particle or
//    is empty (no gas: no convection, no drying); `external_heat_W` is the window-average contact and
//    wall heat per particle (W, positive into the particle) or empty;
//  - after advance(), exchange() holds what each particle exchanged in that window, for the cell
//    sources and the conservation ledger.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "kiln/bridge/fields.hpp"
#include "kiln/io/restart_io.hpp"
#include "kiln/scene/scene_file.hpp"
#include "ode/batch_integrator.hpp"
#include "thermal/gas_sample.hpp"
#include "thermal/material.hpp"

namespace kiln::particles {

/// Drying regime of a particle (the numbers are stored in HDF5 output).
enum class Regime : std::int8_t {
  wet_surface = 0,    // liquid reaches the surface: pre-heating and constant-rate period
  receding_core = 1,  // dry crust around a wet core: falling-rate period
  dry = 2,            // no liquid left (heating only; condensation can wet it again)
  evaporated = 3,     // a pure droplet whose last water evaporated: nothing is left (see evaporated())
};

/// What one particle is at insertion.
struct ParticleSpec {
  double diameter_m = 0;
  double temperature_K = 0;
  double moisture_dry_basis = 0;  // kg water per kg dry solid (ignored without a drying model)
  /// For pure liquid droplets (material without solids): the liquid mass is set from the diameter.
};

/// Energy and water each particle exchanged during the last window (all positive into the particle,
/// except vapour_released_kg which is positive for evaporation).
struct WindowExchange {
  std::vector<double> heat_from_gas_J;      // convective heat received from the gas
  std::vector<double> external_heat_J;      // contact and wall heat received
  std::vector<double> vapour_released_kg;   // water evaporated (negative when condensing)
  std::vector<double> vapour_enthalpy_J;    // enthalpy carried away by that vapour
};

class ThermalCore {
 public:
  /// Builds the models the scene names ([material], optional [heat_transfer], [mass_transfer],
  /// [drying], [integrator]); a family the scene leaves out is never built.
  explicit ThermalCore(const SceneFile& scene);
  ~ThermalCore();
  ThermalCore(ThermalCore&&) noexcept;
  ThermalCore& operator=(ThermalCore&&) noexcept;

  [[nodiscard]] std::size_t size() const noexcept;
  void append(const ParticleSpec& spec);
  /// Throws std::invalid_argument for a particle append would refuse (more water than its pores hold),
  /// without appending it (a scene check draws the particles one by one).
  void check(const ParticleSpec& spec) const;
  void swap_remove(std::size_t index);

  void advance(double t_s, double dt_s, std::span<const GasSample> gas, std::span<const double> external_heat_W);

  [[nodiscard]] std::span<const double> temperature_K() const;
  [[nodiscard]] std::span<const double> moisture_kg() const;  // empty without a drying model
  [[nodiscard]] std::span<const double> dry_mass_kg() const;
  [[nodiscard]] std::span<const double> diameter_m() const;
  /// Total mass (solid + liquid) of particle i [kg]; the DEM reads it after each window.
  [[nodiscard]] double mass_kg(std::size_t i) const;
  [[nodiscard]] Regime regime(std::size_t i) const;
  /// Water on the surface of particle i [kg]: what lies above the critical moisture (all of it for a
  /// model without a falling rate), the constant-rate period's water; 0 without drying or when dry.
  [[nodiscard]] double surface_water_kg(std::size_t i) const;
  /// True for a pure droplet (no solids) whose water has all evaporated: it holds no mass, enthalpy
  /// or diameter and exchanges nothing more (no gas film, no capacity). It keeps its slot, so that
  /// fixed populations keep their order (droplets never move: the DEM needs solids), and shows the
  /// gas temperature of its last window as temperature_K(); summaries count and average the
  /// particles that have not evaporated. A droplet with solids leaves a dry residue (Regime::dry).
  [[nodiscard]] bool evaporated(std::size_t i) const;
  [[nodiscard]] const WindowExchange& exchange() const;
  [[nodiscard]] const Material& material() const;
  [[nodiscard]] bool has_drying() const;
  [[nodiscard]] bool has_gas_heat_transfer() const;
  /// The fields its models exchange with the gas in a coupled run (ThermalModels::exchanged_fields).
  [[nodiscard]] bridge::FieldUse exchanged_fields() const;
  /// Enthalpy of particle i [J] relative to 298.15 K (liquid water and solid); for ledgers.
  [[nodiscard]] double enthalpy_J(std::size_t i) const;
  /// A per-particle array the core holds, for memory reports: name ("window." and "exchange."
  /// prefixes for the per-window ones, sized by the last advance) and its size in bytes.
  struct HeldArray {
    std::string name;
    std::size_t bytes = 0;
  };
  /// Every non-empty per-particle array; only those of the models the scene built (a heat-only core
  /// holds no moisture or vapour array).
  [[nodiscard]] std::vector<HeldArray> arrays() const;
  /// Sum of arrays() per particle [bytes] (0 without particles).
  [[nodiscard]] double bytes_per_particle() const;
  /// Work counters of every integrator so far (steps, right-hand sides, restarts...).
  [[nodiscard]] IntegrationStats integration_stats() const;

  /// What the core carries from one window to the next (per-particle states, constants, dry-out
  /// flags), by name, for restart files. restore() replaces every particle with the saved ones; the
  /// integrators then start afresh (CVODE's step history is not saved).
  [[nodiscard]] restart::Arrays saved() const;
  void restore(const restart::Arrays& saved);
  /// The integrators start afresh at the next window: a restart point, so that a run continued
  /// from it integrates exactly as this one does.
  void restart_integrators();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kiln::particles
