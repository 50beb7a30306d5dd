#include "heat/gunn.hpp"

#include <cmath>

namespace kiln::particles {

double gunn_number(double re, double pr, double eps) {
  const double re_s = eps * re;
  const double pr13 = std::cbrt(pr);
  return (7.0 - 10.0 * eps + 5.0 * eps * eps) * (1.0 + 0.7 * std::pow(re_s, 0.2) * pr13) +
         (1.33 - 2.4 * eps + 1.2 * eps * eps) * std::pow(re_s, 0.7) * pr13;
}

}  // namespace kiln::particles
