#pragma once
// The gas around one particle during one coupling window.

namespace kiln::particles {

struct GasSample {
  double temperature_K = 293.15;
  double pressure_Pa = 101325.0;
  double vapour_mass_fraction = 0.0;  // kg vapour per kg humid gas
  double slip_speed_m_per_s = 0.0;    // |u_gas - u_particle|
  double porosity = 1.0;              // gas volume fraction in the particle's neighbourhood
};

}  // namespace kiln::particles
