#pragma once
#include "drying/drying_model.hpp"

namespace kiln::particles {

/// Constant-rate (surface-saturated) drying: the surface stays at p_sat(T) until the water is gone,
/// and the rate is set by the external film with a Sherwood correlation (Li-Mason eqs. 26-28 and 32,
/// in Stefan form, see drying/evaporation.hpp). Pure droplets and free-water films follow this law.
class ConstantRate final : public DryingModel {
 public:
  explicit ConstantRate(const Params&) {}
  void evaporation_rates(std::span<const DryingPoint> points, std::span<double> rate) const override;
  [[nodiscard]] bool has_falling_rate() const override { return false; }
};

}  // namespace kiln::particles
