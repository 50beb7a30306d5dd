#pragma once
#include "gas_properties/gas_model.hpp"

namespace kiln::fluid {

/// Every property given as a number in the scene (for validation cases in non-dimensional form).
class ConstantGas final : public ReferenceStateGas {
 public:
  explicit ConstantGas(const Params& p);
  [[nodiscard]] bool temperature_dependent() const override { return false; }
  void evaluate(std::span<const double> T, std::span<double> mu, std::span<double> k,
                std::span<double> D) const override;

 private:
  double mu_, k_, D_;
};

}  // namespace kiln::fluid
