#include "drag/richardson_zaki.hpp"

#include <cmath>

#include "drag/schiller_naumann.hpp"

namespace kiln::particles {

namespace {
const double gibilaro_factor = std::pow(0.4, 1.8) / 3.0;  // Ergun at eps = 0.4 carried by eps^-1.8
}

double richardson_zaki_exponent(double eps, double re) {
  const double cd_s = schiller_naumann_cd_re(re) / re;
  return 2.8 - std::log(gibilaro_factor / cd_s * (7.0 + 600.0 * (1.0 - 0.4) / (eps * re))) / std::log(eps);
}

double richardson_zaki_cd_re(double eps, double re) {
  return gibilaro_factor * (7.0 * re + 600.0 * (1.0 - 0.4) / eps) * std::pow(eps, -2.8);
}

}  // namespace kiln::particles
