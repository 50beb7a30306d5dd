#include "drag/drag_law.hpp"

#include "kiln/units/constants.hpp"

namespace kiln::particles {

double particle_reynolds(const DragSample& s) {
  return s.gas_density_kg_per_m3 * s.diameter_m * s.slip_speed_m_per_s / s.gas_viscosity_Pa_s;
}

double stokes_coefficient(double mu, double d) { return 3.0 * constants::pi * mu * d; }

double beta_from_cd_re(double cd_re, double mu, double d) { return constants::pi / 8.0 * mu * d * cd_re; }

double pressure_gradient_force(double volume, double grad_p) { return -volume * grad_p; }

}  // namespace kiln::particles
