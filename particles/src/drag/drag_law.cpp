#include "drag/drag_law.hpp"

namespace kiln::particles {

double particle_reynolds(const DragSample& s) {
  return drag::particle_reynolds(s.gas_density_kg_per_m3, s.diameter_m, s.slip_speed_m_per_s, s.gas_viscosity_Pa_s);
}

double pressure_gradient_force(double volume, double grad_p) { return -volume * grad_p; }

}  // namespace kiln::particles
