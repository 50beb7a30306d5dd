#include "heat/ranz_marshall.hpp"

#include <cmath>

namespace kiln::particles {

double ranz_marshall_number(double re, double pr) { return 2.0 + 0.6 * std::sqrt(re) * std::cbrt(pr); }

}  // namespace kiln::particles
