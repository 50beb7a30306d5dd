#pragma once
#include "gas_properties/gas_model.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"

namespace kiln::fluid {

/// Humid air from kiln's property library: ideal-gas density and mass-weighted heat capacity at the
/// reference state (kiln::humid_air), Sutherland viscosity and conductivity of air at the local
/// temperature (kiln::air, fitted to Lemmon & Jacobsen 2004), vapour diffusivity by a named law.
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

 private:
  double gas_constant_;
  const VapourDiffusivityLaw* law_;
};

}  // namespace kiln::fluid
