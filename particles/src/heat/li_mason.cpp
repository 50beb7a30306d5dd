#include "heat/li_mason.hpp"

#include <cmath>

namespace kiln::particles {

double li_mason_number(double re, double pr, double eps, double n) {
  const double void_factor = std::pow(eps, n);
  const double pr13 = std::cbrt(pr);
  if (re <= 200.0) return 2.0 + 0.6 * void_factor * std::sqrt(re) * pr13;
  if (re <= 1500.0) return 2.0 + void_factor * pr13 * (0.5 * std::sqrt(re) + 0.02 * std::pow(re, 0.8));
  return 2.0 + 4.5e-5 * void_factor * std::pow(re, 1.8);
}

LiMason::LiMason(const Params& p) : exponent_(p.number_or("voidage_exponent", 3.5, Range::closed(0.0, 10.0))) {}

}  // namespace kiln::particles
