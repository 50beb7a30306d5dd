#pragma once
// Prescribed-mode drag of a fixed bed ([fluid.prescribed.drag]): beta from the local porosity and
// gas speed, refreshed every step (the coupled solver gets beta from the particles instead).
//
// The correlations are the particles' own (kiln/correlations/drag.hpp): a bed of fixed spheres of
// diameter d has n = (1 - eps) / V_p of them per m^3, each with beta_i at the slip |u| (the gas
// speed, interstitial), so beta = n beta_i [kg/(m^3 s)] and the gas feels -beta u. In a uniform bed
// eps dp/dx = -beta U / eps with U = eps u superficial. `model = "wen_yu"` here and in [drag] is the
// same equation (Gidaspow 1994 eq. 5.68), per volume here and per particle there.
#include <memory>
#include <span>

#include "kiln/correlations/drag.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

class BedDrag {
 public:
  virtual ~BedDrag() = default;
  /// beta [kg/(m^3 s)] for gas volume fraction eps < 1 (0 where eps >= 1: no particles).
  [[nodiscard]] virtual double beta(double eps, double mu, double rho, double speed) const = 0;
};

/// A bed of spheres ([fluid.prescribed.drag] particle_diameter_m) with one of kiln::drag's laws.
template <double (*Beta)(double porosity, double reynolds, double viscosity, double diameter)>
class FixedBedDrag final : public BedDrag {
 public:
  explicit FixedBedDrag(const Params& p) : d_(p.number("particle_diameter_m", Range::positive())) {}
  [[nodiscard]] double beta(double eps, double mu, double rho, double speed) const override {
    if (eps >= 1.0) return 0.0;
    return drag::per_volume(Beta(eps, drag::particle_reynolds(rho, d_, speed, mu), mu, d_), eps, d_);
  }

 private:
  double d_;
};

std::span<const ModelEntry<BedDrag>> bed_drag_models();

}  // namespace kiln::fluid
