#include "coupling/fluid_restart.hpp"

#include <spdlog/spdlog.h>

namespace kiln::fluid::coupling {

namespace {

constexpr std::string_view fluid_restart_format = "kiln coupled fluid restart 1";

std::vector<double> values(const SourceTotals& s) { return {s.volume_time_m3s, s.heat_J, s.vapour_kg, s.vapour_enthalpy_J}; }
SourceTotals totals(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }

}  // namespace

void write_fluid_restart(const std::filesystem::path& file, const FluidSolver& solver, const FluidRestart& r) {
  restart::write_file(file, fluid_restart_format, r.at, [&](const h5::Group& root) {
    root.set_attribute("regular_output_s", r.outputs.at(1));
    restart::write_arrays(root.create_group("solver"), solver.restart_state());
    restart::write_arrays(root.create_group("books"), {{"received", values(r.received.all)},
                                                       {"received_in_solid_cells", values(r.received.solid_cells)},
                                                       {"outputs", r.outputs}});
  });
  spdlog::info("fluid_restart.h5: window {} at t = {:.6g} s", r.at.window, r.at.time_s);
}

FluidRestart read_fluid_restart(const std::filesystem::path& file, FluidSolver& solver) {
  FluidRestart r;
  const auto f = restart::open_file(file, fluid_restart_format, r.at);
  solver.restore(restart::read_arrays(f.root().open_group("solver")));
  const auto books = restart::read_arrays(f.root().open_group("books"));
  r.received = {totals(restart::take(books, "received", 4)), totals(restart::take(books, "received_in_solid_cells", 4))};
  r.outputs = restart::take(books, "outputs", 2);
  return r;
}

}  // namespace kiln::fluid::coupling
