#include "drag/di_felice.hpp"

#include <cmath>

namespace kiln::particles {

double di_felice_exponent(double x) {
  if (!(x > 0.0)) return 3.7;  // log10 x -> -inf: the exponential vanishes
  const double a = 1.5 - std::log10(x);
  return 3.7 - 0.65 * std::exp(-0.5 * a * a);
}

double di_felice_cd_re(double x) {
  const double b = 0.63 * std::sqrt(x) + 4.8;
  return b * b;
}

double DiFelice::one(const DragSample& s) const {
  const double eps = s.porosity, x = eps * particle_reynolds(s);
  return beta_from_cd_re(di_felice_cd_re(x), s.gas_viscosity_Pa_s, s.diameter_m) * std::pow(eps, 2.0 - di_felice_exponent(x));
}

}  // namespace kiln::particles
