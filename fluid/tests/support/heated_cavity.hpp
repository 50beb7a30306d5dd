#pragma once
// The differentially heated square cavity of de Vahl Davis (1983, Int. J. Numer. Methods Fluids 3,
// 249-264): air in a square box, the left wall hot, the right wall cold, top and bottom adiabatic,
// gravity down; pseudo-2-D (one cell layer between symmetry planes).
#include <string>

namespace kiln::fluid::testing {

struct CavityNusselt {
  double hot = 0.0;   // mean Nusselt number at the hot wall, (L / dT) mean(dT/dx at the wall)
  double cold = 0.0;  // ... at the cold wall
  double thermodynamic_pressure_ratio = 1.0;  // p_0 at the end over p_0 at the start
  int steps = 0;
};

/// The cavity at Rayleigh number `rayleigh` (g beta dT L^3 / (nu alpha) with the properties of air at
/// the mean temperature T_0 and beta = 1/T_0) on an n x n grid, hot and cold walls at
/// T_0 (1 +- epsilon), humid_air with `density` ("boussinesq" or "ideal_gas"), run until the mean
/// Nusselt number changes by less than 1e-4 over 0.01 diffusive times L^2/alpha, with the same heat
/// through both walls to 1e-3 (or until `max_diffusive_times`).
CavityNusselt heated_cavity_nusselt(double rayleigh, int n, const std::string& density, double epsilon,
                                    double mean_temperature_K = 300.0, double max_diffusive_times = 1.0);

}  // namespace kiln::fluid::testing
