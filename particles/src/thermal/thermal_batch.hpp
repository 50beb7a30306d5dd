#pragma once
// The heat and moisture balance of a contiguous range of particles as an OdeBatch.
//
// State per particle: [H, m, E_gas, E_vap] with drying, [H, E_gas] without:
//   H     enthalpy (solid + liquid) relative to 298.15 K [J]; T = T_ref + H / (m_s c_s + m c_l)
//   m     liquid water [kg]
//   E_gas heat received from the gas since the run started [J]          (accumulator)
//   E_vap enthalpy carried away by evaporated water since the start [J] (accumulator)
// Balance (Li-Mason 2002 eq. 18-19 in enthalpy form, which BDF and Euler methods conserve exactly):
//   dH/dt = hA (T_g - T) + Q_ext - W h_v(T),   h_v = c_l (T - T_ref) + L(T)
//   dm/dt = -W,  dE_gas/dt = hA (T_g - T),  dE_vap/dt = W h_v(T)
// so that (m c_s + m c_l) dT/dt = hA (T_g - T) + Q_ext - W L(T) as the issue states it, and the
// linear invariant H - E_gas + E_vap - Q_ext t holds to round-off for every integrator.
#include <cstdint>
#include <span>
#include <vector>

#include "ode/ode_batch.hpp"
#include "thermal/particle_arrays.hpp"
#include "thermal/thermal_models.hpp"

namespace kiln::particles {

/// Layout of a particle's state block.
struct StateLayout {
  bool drying = false;
  [[nodiscard]] std::size_t states() const noexcept { return drying ? 4 : 2; }
  [[nodiscard]] std::size_t dynamic() const noexcept { return drying ? 2 : 1; }
  static constexpr std::size_t enthalpy = 0;
  static constexpr std::size_t moisture = 1;  // only with drying
  [[nodiscard]] std::size_t heat_from_gas() const noexcept { return drying ? 2 : 1; }
  [[nodiscard]] std::size_t vapour_enthalpy() const noexcept { return 3; }  // only with drying
};

/// Temperature from enthalpy for a particle of given dry mass and moisture.
double temperature_from_enthalpy(double enthalpy_J, double dry_mass_kg, double moisture_kg, double solid_cp);
/// Enthalpy relative to 298.15 K of a particle at temperature T.
double enthalpy_at(double temperature_K, double dry_mass_kg, double moisture_kg, double solid_cp);
/// Diameter of a pure liquid droplet of mass m.
double droplet_diameter(double liquid_mass_kg);

class ThermalBatch final : public OdeBatch {
 public:
  /// `dry_flags` holds one flag per particle of the whole core (indexed like `constants`).
  ThermalBatch(const ThermalModels& models, const ParticleConstants& constants, const WindowConstants& window,
               std::span<std::uint8_t> dry_flags, std::size_t first, std::size_t count, double relative_tolerance);

  [[nodiscard]] std::size_t particles() const override { return count_; }
  [[nodiscard]] std::size_t states() const override { return layout_.states(); }
  [[nodiscard]] std::size_t dynamic_states() const override { return layout_.dynamic(); }
  void derivatives(std::span<const double> y, std::span<double> ydot) override;
  void limited_derivatives(std::span<const double> y, std::span<const double> y_start, double h,
                           std::span<double> ydot) override;
  void jacobian_block(std::size_t particle, std::span<const double> y, std::span<double> jac) override;
  [[nodiscard]] std::size_t roots_per_particle() const override;
  void roots(std::span<const double> y, std::span<double> g) override;
  bool on_root(std::size_t particle, std::size_t which, int direction, double time_left_s,
               std::span<double> y) override;
  bool after_step(std::size_t particle, std::span<double> y) override;
  bool end_of_window(std::span<double> y) override;
  void absolute_tolerances(std::span<double> atol) const override;
  void constraints(std::span<double> c) const override;

  /// Dry-out threshold of a particle [kg]: below it the remaining water evaporates at once. With a
  /// drying model only: the moisture constants and dry flags are empty without one, so every reader
  /// of them here runs only with layout_.drying (or roots, which exist only then).
  [[nodiscard]] double dry_threshold_kg(std::size_t particle) const;
  [[nodiscard]] std::size_t regime_switches() const noexcept { return regime_switches_; }

 private:
  struct Rates {
    double heat_from_gas_W = 0;
    double evaporation_kg_per_s = 0;
    double vapour_enthalpy_J_per_kg = 0;
  };
  // Rates of particles [begin, begin + n) of this batch for the states y (n blocks).
  void rates(std::size_t begin, std::size_t n, std::span<const double> y, std::span<Rates> out);
  void assemble(std::size_t begin, std::span<const Rates> r, std::span<double> ydot) const;
  void snap_dry(std::size_t particle, std::span<double> y) const;
  [[nodiscard]] double heat_capacity_of_solids(std::size_t global) const;

  const ThermalModels& models_;
  const ParticleConstants& constants_;
  const WindowConstants& window_;
  std::span<std::uint8_t> dry_;
  std::size_t first_, count_;
  StateLayout layout_;
  double rtol_;
  std::vector<Rates> rates_;
  std::vector<DryingPoint> points_;
  std::vector<double> evaporation_;
  std::vector<double> temperature_;
  std::size_t regime_switches_ = 0;
};

}  // namespace kiln::particles
