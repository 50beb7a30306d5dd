#pragma once
#include "gas_properties/gas_model.hpp"

namespace kiln::fluid {

/// Every property given as a number in the scene (for validation cases in non-dimensional form).
class ConstantGas final : public GasModel {
 public:
  explicit ConstantGas(const Params& p);
  [[nodiscard]] double density() const override { return rho_; }
  [[nodiscard]] double heat_capacity() const override { return cp_; }
  [[nodiscard]] double pressure() const override { return pressure_; }
  [[nodiscard]] bool temperature_dependent() const override { return false; }
  void evaluate(std::span<const double> T, std::span<double> mu, std::span<double> k,
                std::span<double> D) const override;

 private:
  double rho_, mu_, k_, cp_, D_, pressure_;
};

}  // namespace kiln::fluid
