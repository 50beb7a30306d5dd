#include "drag/gidaspow.hpp"

#include "drag/wen_yu.hpp"
#include "kiln/units/constants.hpp"

namespace kiln::particles {

double ergun_coefficient(const DragSample& s) {
  const double eps = s.porosity;
  return constants::pi * s.gas_viscosity_Pa_s * s.diameter_m / 6.0 *
         (150.0 * (1.0 - eps) / eps + 1.75 * particle_reynolds(s));
}

double Gidaspow::one(const DragSample& s) const {
  return s.porosity < 0.8 ? ergun_coefficient(s) : wen_yu_coefficient(s);
}

}  // namespace kiln::particles
