#include "drag/huilin_gidaspow.hpp"

#include <cmath>

#include "drag/gidaspow.hpp"
#include "drag/wen_yu.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

double huilin_gidaspow_ergun_weight(double eps) { return std::atan(150.0 * 1.75 * (0.8 - eps)) / constants::pi + 0.5; }

double HuilinGidaspow::one(const DragSample& s) const {
  const double psi = huilin_gidaspow_ergun_weight(s.porosity);
  return psi * ergun_coefficient(s) + (1.0 - psi) * wen_yu_coefficient(s);
}

}  // namespace kiln::particles
