#include "drag/schiller_naumann.hpp"

#include <algorithm>
#include <cmath>

namespace kiln::particles {

double schiller_naumann_cd_re(double re) { return std::max(24.0 * (1.0 + 0.15 * std::pow(re, 0.687)), 0.44 * re); }

}  // namespace kiln::particles
