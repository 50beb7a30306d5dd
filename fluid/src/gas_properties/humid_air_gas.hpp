#pragma once
#include "gas_properties/gas_model.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"

namespace kiln::fluid {

/// Humid air from kiln's property library: ideal-gas density and mass-weighted heat capacity at the
/// reference state (kiln::humid_air), Sutherland viscosity and conductivity of air at the local
/// temperature (kiln::air, fitted to Lemmon & Jacobsen 2004), vapour diffusivity by a named law.
/// `density = "reference"` (default) keeps the density of the reference state, `"ideal_gas"` takes
/// rho = p_0 M(Y) / (R T) of the local state (low-Mach), `"boussinesq"` the reference density with
/// the buoyancy density rho_ref + (d rho/d T)(T - T_ref) + (d rho/d Y)(Y - Y_ref) of the ideal gas.
class HumidAirGas final : public ReferenceStateGas {
 public:
  explicit HumidAirGas(const Params& p);
  [[nodiscard]] bool temperature_dependent() const override { return true; }
  void evaluate(std::span<const double> T, std::span<double> mu, std::span<double> k,
                std::span<double> D) const override;
  /// Ideal gas: sqrt(gamma R_s T) with R_s = p / (rho T) and gamma = c_p / (c_p - R_s) of the
  /// reference state.
  [[nodiscard]] double speed_of_sound(double temperature_K) const override;
  /// The range of kiln::air's fits (250-650 K).
  [[nodiscard]] std::optional<std::pair<double, double>> fitted_temperatures() const override;
  [[nodiscard]] DensityForm density_form() const override { return form_; }
  /// The ideal gas takes c_p of the local state.
  [[nodiscard]] bool local_heat_capacity() const override { return form_ == DensityForm::ideal_gas; }
  /// c_p of kiln::humid_air at the mean of T and T_ref: the mean over [T_ref, T] to second order
  /// (exact for a c_p linear in T; kiln::air's c_p is smooth and varies by 2.4 % over 250-650 K).
  [[nodiscard]] double sensible_heat_capacity(double T, double Y, double reference_K) const override;
  void evaluate_density(std::span<const double> T, std::span<const double> Y, double p0,
                        std::span<double> rho) const override;

 private:
  DensityForm form_;
  double reference_T_, reference_Y_, drho_dT_, drho_dY_;
  double gas_constant_;
  const VapourDiffusivityLaw* law_;
};

}  // namespace kiln::fluid
