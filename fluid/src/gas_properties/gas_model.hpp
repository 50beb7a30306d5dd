#pragma once
// Gas properties per cell. Density and heat capacity are constant in this version of the solver
// (incompressible gas; the density is stored per cell so that an ideal-gas model can follow);
// viscosity, conductivity and vapour diffusivity may depend on the local temperature.
#include <memory>
#include <span>
#include <string>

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
};

/// The [fluid.gas] family: `model = "constant"` or `"humid_air"`.
std::span<const ModelEntry<GasModel>> gas_models();

}  // namespace kiln::fluid
