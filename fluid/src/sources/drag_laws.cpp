#include "sources/drag_laws.hpp"

#include <cmath>

namespace kiln::fluid {

double schiller_naumann_cd(double re) {
  if (re <= 0.0) return 0.0;  // the product Cd * Re stays finite; callers multiply by |u|
  return re < 1000.0 ? 24.0 / re * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44;
}

double wen_yu_beta(double eps, double mu, double rho, double speed, double d) {
  const double re = eps * rho * speed * d / mu;
  if (re <= 0.0) return 0.75 * 24.0 * mu / (d * d) * (1.0 - eps) * std::pow(eps, -2.65);  // Stokes limit
  return 0.75 * schiller_naumann_cd(re) * eps * (1.0 - eps) * rho * speed / d * std::pow(eps, -2.65);
}

}  // namespace kiln::fluid
