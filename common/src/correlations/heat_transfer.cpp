// The correlations of kiln/correlations/heat_transfer.hpp (papers and equations there). The
// operation order is the one the committed expected outputs were produced with: keep it.
#include "kiln/correlations/heat_transfer.hpp"

#include <cmath>

namespace kiln::heat_transfer {

double ranz_marshall_number(double re, double pr) { return 2.0 + 0.6 * std::sqrt(re) * std::cbrt(pr); }

double li_mason_number(double re, double pr, double eps, double n) {
  const double void_factor = std::pow(eps, n);
  const double pr13 = std::cbrt(pr);
  if (re <= 200.0) return 2.0 + 0.6 * void_factor * std::sqrt(re) * pr13;
  if (re <= 1500.0) return 2.0 + void_factor * pr13 * (0.5 * std::sqrt(re) + 0.02 * std::pow(re, 0.8));
  return 2.0 + 4.5e-5 * void_factor * std::pow(re, 1.8);
}

double gunn_number(double re, double pr, double eps) {
  const double re_s = eps * re;
  const double pr13 = std::cbrt(pr);
  return (7.0 - 10.0 * eps + 5.0 * eps * eps) * (1.0 + 0.7 * std::pow(re_s, 0.2) * pr13) +
         (1.33 - 2.4 * eps + 1.2 * eps * eps) * std::pow(re_s, 0.7) * pr13;
}

}  // namespace kiln::heat_transfer
