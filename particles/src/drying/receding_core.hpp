#pragma once
#include "drying/drying_model.hpp"

namespace kiln::particles {

/// Abuaf & Staub (1986) receding wet core, as in Li-Mason 2002 eqs. 26-32: above the critical
/// moisture the surface is wet (constant rate, film only); below it a dry crust of porosity eps and
/// tortuosity tau grows inwards, the wet core (at p_sat(T)) shrinks as d_i = d (m/m_crit)^(1/3), and
/// vapour diffuses through the crust (Stefan, D_eff = eps D_v / tau) and then the film, in series.
/// The rate is continuous at m = m_crit (no crust resistance yet) and falls to zero as d_i -> 0.
class RecedingCore final : public DryingModel {
 public:
  explicit RecedingCore(const Params& p);
  void evaporation_rates(std::span<const DryingPoint> points, std::span<double> rate) const override;
  [[nodiscard]] bool has_falling_rate() const override { return true; }
  /// eps / tau of the crust [-].
  [[nodiscard]] double diffusivity_factor() const noexcept { return porosity_ / tortuosity_; }

 private:
  double porosity_;
  double tortuosity_;
};

}  // namespace kiln::particles
