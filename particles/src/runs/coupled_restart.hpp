#pragma once
// DIR/particles_restart.h5: where the particle side of a coupled run stood at a window boundary
// (a stop on request, a stop of the fluid, or every [run] restart_interval_s), so that
// `kiln-particles SCENE --continue-from DIR/particles_restart.h5` continues it there. It holds the
// DEM state (runs/restart.hpp, lists kept) or the positions of fixed particles, the thermal core, the books behind ledger.csv and the
// end-of-run verdict, the output bookkeeping and, in the parallel scheme, the sources of the last
// window that go out with the next WINDOW. kiln-fluid writes fluid_restart.h5 at the same window.
#include <filesystem>
#include <optional>

#include "runs/restart.hpp"
#include "kiln/io/restart_io.hpp"

namespace kiln::particles {

inline constexpr std::string_view particles_restart_format = "kiln coupled particles restart 2";

struct CoupledRestart {
  restart::WindowPoint at;
  double regular_output_s = 0;  // last output on the output grid: later rows are dropped on continuing
  double evaporated_kg = 0;     // since the last output row
  double last_output_s = 0;
  std::optional<dem::DemSystem::State> dem;
  dem::RestartExtras dem_extras;
  std::vector<double> fixed_xyz;  // particles without DEM: x, y, z of each
  restart::Arrays thermal, books;
  std::optional<restart::Arrays> pending;  // parallel: outbox fields, "sent:" and "exchanged:" totals
};

void write_coupled_restart(const std::filesystem::path& file, const CoupledRestart& r);
[[nodiscard]] CoupledRestart read_coupled_restart(const std::filesystem::path& file);

}  // namespace kiln::particles
