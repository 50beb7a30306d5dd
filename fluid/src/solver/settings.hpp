#pragma once
// Solver settings read from [fluid], [fluid.initial], [fluid.time] and [fluid.numerics].
#include <array>
#include <limits>
#include <string>

#include "equations/momentum.hpp"
#include "kiln/scene/params.hpp"
#include "linear_solvers/multigrid.hpp"

namespace kiln::fluid {

struct TimeSettings {
  double fixed_step_s = 0.0;  // > 0: fixed step ([fluid.time] time_step_s)
  double courant = 1.0;       // adaptive target
  double max_courant = 2.0;   // a fixed step beyond this is refused
  double max_step_s = std::numeric_limits<double>::infinity();
  std::string where;          // file:line of [fluid.time] for error messages
};

struct FluidSettings {
  std::array<double, 3> gravity_m_s2{};
  bool energy = true;
  bool vapour = true;
  bool vapour_given = false;  // [fluid] vapour set in the scene; else a coupled run solves it only when exchanged
  bool vapour_mass_source_in_continuity = true;
  std::array<double, 3> initial_velocity_m_s{};
  double initial_temperature_K = 293.15;
  double initial_vapour_mass_fraction = 0.0;
  TimeSettings time;
  MomentumSettings momentum;
  MultigridSettings pressure;
  std::string scalar_limiter = "van_leer";
};

/// Reads the settings; `gas_pressure_Pa` converts an initial relative humidity.
FluidSettings read_settings(const Params& fluid, double gas_pressure_Pa);

}  // namespace kiln::fluid
