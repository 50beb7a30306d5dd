#pragma once
// Prescribed-mode drag of a fixed bed ([fluid.prescribed.drag]): beta from the local porosity and
// gas speed, refreshed every step (the coupled solver gets beta from the particles instead).
#include <memory>
#include <span>

#include "kiln/registry/model_registry.hpp"
#include "sources/drag_laws.hpp"

namespace kiln::fluid {

class BedDrag {
 public:
  virtual ~BedDrag() = default;
  /// beta [kg/(m^3 s)] for gas volume fraction eps < 1 (0 where eps >= 1: no particles).
  [[nodiscard]] virtual double beta(double eps, double mu, double rho, double speed) const = 0;
};

template <double (*Law)(double, double, double, double, double)>
class FixedBedDrag final : public BedDrag {
 public:
  explicit FixedBedDrag(const Params& p) : d_(p.number("particle_diameter_m", Range::positive())) {}
  [[nodiscard]] double beta(double eps, double mu, double rho, double speed) const override {
    return eps >= 1.0 ? 0.0 : Law(eps, mu, rho, speed, d_);
  }

 private:
  double d_;
};

std::span<const ModelEntry<BedDrag>> bed_drag_models();

}  // namespace kiln::fluid
