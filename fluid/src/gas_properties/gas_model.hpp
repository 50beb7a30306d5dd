#pragma once
// Gas properties per cell. Density and heat capacity are constant in this version of the solver
// (incompressible gas; the density is stored per cell so that an ideal-gas model can follow);
// viscosity, conductivity and vapour diffusivity may depend on the local temperature.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>

#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

class GasModel {
 public:
  virtual ~GasModel() = default;
  [[nodiscard]] virtual double density() const = 0;        // kg/m^3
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
};

/// What the gas models of this (constant-density) solver share: density, heat capacity and
/// operating pressure fixed at the reference state, set by each model's constructor.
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
