#include "drag/wen_yu.hpp"

#include <cmath>

namespace kiln::particles {

double wen_yu_cd_re(double x) { return x < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(x, 0.687)) : 0.44 * x; }

double wen_yu_coefficient(const DragSample& s) {
  const double eps = s.porosity, x = eps * particle_reynolds(s);
  return beta_from_cd_re(wen_yu_cd_re(x), s.gas_viscosity_Pa_s, s.diameter_m) * std::pow(eps, -2.65);
}

}  // namespace kiln::particles
