#pragma once
// One coupling window on the particle side: the gas on the cells comes in, drag is computed at
// every DEM sub-step from each particle's current velocity and the gas interpolated to it, and
// everything the particles exchange is deposited on the cells with the same weights that
// interpolated the gas (cell_locator.hpp). Sources are time integrals over the sub-steps, sent as
// window averages per total cell volume, so
//     sum_c source_c V_c dT = sum_i (what particle i exchanged in the window)
// holds to round-off for volume x time, drag impulse, heat, vapour and its enthalpy.
//
//   wc.begin_window(gas, positions, diameters, substeps);
//   for each sub-step: wc.substep(x, v, d, dt, drag_force); dem.step();   (wc.append / swap_remove
//                      follow insertions and outlets)
//   wc.gas_samples(samples); thermal.advance(t, dT, samples, contact_heat); wc.add_exchange(thermal.exchange());
//   wc.write(dT, outbox);
//
// The heat and vapour of a window are spread with each particle's weights averaged over up to
// `thermal_samples` sub-steps spread over the window (the last one always), and the gas sample
// handed to the thermal core is interpolated with those same averaged weights (0: the particles
// have no thermal model, nothing is sampled and gas_samples / add_exchange are not used).
//
// Threads (OpenMP): the per-particle work of a sub-step (weights, gas at the particle, drag, force)
// runs in parallel; so do the cell sums, each thread adding to the cells it owns in particle order,
// and the totals are added in particle order on one thread, so the cell sums and totals are the
// same bit for bit with any number of threads.
#include <span>
#include <vector>

#include "coupling/cell_locator.hpp"
#include "drag/drag_law.hpp"
#include "thermal/gas_sample.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles::coupling {

/// The gas of one window on the cells, one span per gas field of the bridge catalogue; a field the
/// schema does not carry is an empty span (gas_pressure absent: 101325 Pa).
using GasOnCells = bridge::GasViews;

struct DragOptions {
  const DragLaw* law = nullptr;   // null: no drag
  bool pressure_gradient_force = false;
  double min_porosity = 0.3;      // porosity handed to the drag law is clamped to [min, 1]
  /// The pressure-gradient force -V_p grad p reads the gas pressure gradient (with a drag law only).
  [[nodiscard]] bridge::FieldUse exchanged_fields() const {
    if (!law || !pressure_gradient_force) return {};
    return {.reads = {{bridge::FieldId::gas_pressure_gradient}}};
  }
};

/// Cell sums of one window (time integrals, not yet divided by V_c dT).
struct CellSums {
  std::vector<double> volume_time;    // sum w V_p dt [m3 s]
  std::vector<double> beta_time;      // sum w beta dt [kg]
  std::vector<double> beta_u_time;    // sum w beta u_p dt [kg m/s], 3 per cell
  std::vector<double> heat_J;         // heat into the gas, - sum w q_gas
  std::vector<double> vapour_kg;      // sum w m_vap; empty when no particle exchanged vapour (no drying)
  std::vector<double> vapour_enthalpy_J;
};

/// What the particles exchanged in the window, summed over particles (for the books).
struct ParticleTotals {
  double volume_time = 0;      // sum V_p dt [m3 s]
  Vec3 drag_impulse;           // sum beta (u_g - u_p) dt [N s] received by the particles
  double drag_impulse_scale = 0;  // sum |beta (u_g - u_p)| dt: what "relative" refers to
  double heat_from_gas_J = 0, vapour_kg = 0, vapour_enthalpy_J = 0;
  double heat_scale_J = 0, vapour_scale_kg = 0, vapour_enthalpy_scale_J = 0;  // sums of |per-particle values|
};

/// Solid volume fraction per cell of spheres at x with diameters d (their volume / cell volume).
[[nodiscard]] std::vector<double> solid_fraction(const CellLocator& cells, std::span<const Vec3> x,
                                                 std::span<const double> diameter_m);

inline constexpr std::size_t default_thermal_samples = 8;

class WindowCoupling {
 public:
  WindowCoupling(const CellLocator& cells, DragOptions drag, std::size_t thermal_samples = default_thermal_samples);

  /// Starts a window: keeps the gas (viewed, not copied: it must outlive the window), computes the
  /// solid fraction at the current positions (for the porosity at the particles) and zeroes the sums.
  void begin_window(const GasOnCells& gas, std::span<const Vec3> x, std::span<const double> diameter_m,
                    long substeps);
  /// One sub-step of dt at the current positions and velocities: drag force on each particle (N,
  /// drag plus pressure-gradient force when enabled) into `force`, and its time integrals into the sums.
  void substep(std::span<const Vec3> x, std::span<const Vec3> v, std::span<const double> diameter_m, double dt,
               std::span<Vec3> force);
  /// Population changes inside the window, in step with the DEM and ThermalCore.
  void append(std::size_t count);
  void swap_remove(std::size_t i);

  /// The gas around each particle over the window (after the last sub-step).
  void gas_samples(std::span<GasSample> out) const;
  /// Deposits the thermal exchange of the window (ThermalCore::exchange(), same particle order).
  void add_exchange(const WindowExchange& e);

  [[nodiscard]] const CellSums& sums() const noexcept { return sums_; }
  [[nodiscard]] const ParticleTotals& totals() const noexcept { return totals_; }
  /// Window-start solid fraction per cell (before any sub-step).
  [[nodiscard]] const std::vector<double>& start_solid_fraction() const noexcept { return start_solid_; }
  [[nodiscard]] const CellLocator& cells() const noexcept { return cells_; }
  /// beta_i [kg/s] of the last sub-step (empty without drag), for the explicit-drag stability check.
  [[nodiscard]] const std::vector<double>& last_beta() const noexcept { return beta_; }

 private:
  struct Weighted {
    std::uint32_t cell;
    double weight;
  };
  void sample_thermal(std::size_t i);
  void gas_at_particles(std::span<const Vec3> v, std::span<const double> diameter_m);
  void drag_coefficients();
  void add_to_sums(std::span<const Vec3> v, std::span<const double> diameter_m, double dt);
  void add_to_totals(std::span<const Vec3> v, std::span<const double> diameter_m, double dt);
  void add_to_cells(std::span<const Vec3> v, std::span<const double> diameter_m, double dt, std::size_t owner,
                    std::size_t owners);
  [[nodiscard]] double interpolate_mean(std::size_t i, std::span<const double> field, double fallback) const;

  const CellLocator& cells_;
  DragOptions drag_;
  std::size_t thermal_samples_;
  GasOnCells gas_;
  std::vector<double> porosity_cells_, start_solid_;
  long substeps_ = 1, substep_ = 0;
  WeightTable w_;
  std::vector<DragSample> drag_in_;
  std::vector<double> beta_;
  std::vector<Vec3> slip_;
  // Per particle over the window.
  std::vector<double> slip_sum_;
  std::vector<long> slip_steps_;
  std::vector<std::vector<Weighted>> thermal_w_;  // summed weights of the samples taken
  std::vector<int> thermal_n_;
  CellSums sums_;
  ParticleTotals totals_;
};

}  // namespace kiln::particles::coupling
