#pragma once
// DIR/fluid_restart.h5: where the fluid side of a coupled run stood at a window boundary (a stop on
// request, a stop of the controller, or every [run] restart_interval_s): the solver's state
// (solver/restart_state.cpp), the received totals behind balance.csv and the snapshot bookkeeping.
// The controller writes particles_restart.h5 at the same window; `kiln-fluid SCENE --continue-from
// DIR/fluid_restart.h5` continues there.
#include <filesystem>
#include <vector>

#include "coupling/exchange.hpp"
#include "kiln/io/restart_io.hpp"

namespace kiln::fluid::coupling {

struct FluidRestart {
  restart::WindowPoint at;
  ReceivedSources received;
  std::vector<double> outputs;  // CoupledOutputs::saved()
};

void write_fluid_restart(const std::filesystem::path& file, const FluidSolver& solver, const FluidRestart& r);
/// Restores `solver` from the file and returns the rest of what it holds.
[[nodiscard]] FluidRestart read_fluid_restart(const std::filesystem::path& file, FluidSolver& solver);

}  // namespace kiln::fluid::coupling
