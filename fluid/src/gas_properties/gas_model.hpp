#pragma once
// Gas properties per cell. The heat capacity is that of the reference state; viscosity,
// conductivity and vapour diffusivity may depend on the local temperature; the density is constant
// (the reference density), the ideal-gas density of the local state (low-Mach variable density) or
// constant with a Boussinesq buoyancy density, as the model's density_form() says.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

/// How the density enters the equations: `constant` (the reference density everywhere), `ideal_gas`
/// (rho = p_0 M(Y) / (R T) in every term, low-Mach), `boussinesq` (the reference density everywhere
/// but in the buoyancy term, which takes the density linearised about the reference state).
enum class DensityForm { constant, ideal_gas, boussinesq };

class GasModel {
 public:
  virtual ~GasModel() = default;
  /// The reference density [kg/m^3]: the density of a constant-density gas, the density whose
  /// hydrostatic column the solved pressure leaves out (momentum.hpp).
  [[nodiscard]] virtual double density() const = 0;
  [[nodiscard]] virtual double heat_capacity() const = 0;  // J/(kg K)
  /// Operating pressure [Pa]: the solver's pressure field is relative to it.
  [[nodiscard]] virtual double pressure() const = 0;
  /// True when transport properties depend on temperature (then evaluate() runs every step).
  [[nodiscard]] virtual bool temperature_dependent() const = 0;
  /// Viscosity [Pa s], conductivity [W/(m K)] and vapour diffusivity [m^2/s] at each temperature;
  /// `diffusivity` is empty when the solver transports no vapour (then none is computed).
  virtual void evaluate(std::span<const double> temperature_K, std::span<double> viscosity,
                        std::span<double> conductivity, std::span<double> diffusivity) const = 0;
  /// Speed of sound [m/s] at temperature T, for the Mach-number check of a solver that takes the
  /// gas as incompressible; 0 for a gas given without one (non-dimensional validation cases).
  [[nodiscard]] virtual double speed_of_sound(double /*temperature_K*/) const { return 0.0; }
  /// The temperatures over which the property fits hold [K] (lowest, highest), or none when the
  /// properties do not depend on temperature.
  [[nodiscard]] virtual std::optional<std::pair<double, double>> fitted_temperatures() const { return std::nullopt; }
  [[nodiscard]] virtual DensityForm density_form() const { return DensityForm::constant; }
  /// True when the energy equation takes c_p of the local state (then sensible_heat_capacity() is used).
  [[nodiscard]] virtual bool local_heat_capacity() const { return false; }
  /// The mean heat capacity [J/(kg K)] between `reference_K` and T at vapour mass fraction Y, so that
  /// the sensible enthalpy is c_bar (T - T_ref).
  [[nodiscard]] virtual double sensible_heat_capacity(double /*temperature_K*/, double /*vapour*/,
                                                      double /*reference_K*/) const { return heat_capacity(); }
  /// For `ideal_gas`: the density [kg/m^3] at each cell's temperature [K] and vapour mass fraction at
  /// the thermodynamic pressure p_0 [Pa]; for `boussinesq`: the buoyancy density, linear in T and Y
  /// about the reference state (p_0 unused). Not called for `constant`.
  virtual void evaluate_density(std::span<const double> /*temperature_K*/, std::span<const double> /*vapour*/,
                                double /*thermodynamic_pressure_Pa*/, std::span<double> /*density*/) const {}
};

/// What the gas models share: reference density, heat capacity and operating pressure fixed at the
/// reference state, set by each model's constructor.
class ReferenceStateGas : public GasModel {
 public:
  [[nodiscard]] double density() const final { return rho_; }
  [[nodiscard]] double heat_capacity() const final { return cp_; }
  [[nodiscard]] double pressure() const final { return pressure_; }

 protected:
  double rho_ = 0.0, cp_ = 0.0, pressure_ = 0.0;
};

/// The [fluid.gas] family: `model = "constant"` or `"humid_air"`.
std::span<const ModelEntry<GasModel>> gas_models();

}  // namespace kiln::fluid
