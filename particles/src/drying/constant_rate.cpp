#include "drying/constant_rate.hpp"

namespace kiln::particles {

void ConstantRate::evaporation_rates(std::span<const DryingPoint> points, std::span<double> rate) const {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    rate[i] = p.dry ? dry_particle_rate(p) : wet_surface_rate(p);
  }
}

}  // namespace kiln::particles
