#include "output/run.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "kiln/io/run_folder.hpp"
#include "kiln/log/stop_request.hpp"
#include "output/field_writer.hpp"
#include "solver/fluid_solver.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::fluid {

int run_prescribed(const SceneFile& scene, const RunOptions& options) {
  const auto run = scene.table("run");
  run.read_elsewhere({"mode"});  // the executable picked the run mode with it
  const double end_time = run.number("end_time_s", quantity::duration_s);
  FluidSolver solver(scene);
  const auto output = read_output_settings(scene.table("fluid"), end_time / 10.0, solver.grid());
  const double interval = output.interval_s;
  const auto& probes = output.probes;
  const double window = run.number_or("window_s", interval, quantity::duration_s);
  scene.check_unread(SceneTables::particles_only());
  if (options.check_only) {
    spdlog::info("scene {} is valid: {} cells, end time {} s", options.scene_file.string(), solver.cells().cell_count(),
                 end_time);
    return 0;
  }
  const RunFolder folder(options.output_dir, "fluid", "kiln-fluid");  // before anything is written there
  FieldWriter fields(options.output_dir, solver.cells());
  std::unique_ptr<ProbeWriter> probe_writer;
  if (!probes.empty()) probe_writer = std::make_unique<ProbeWriter>(options.output_dir / "probes.csv", probes, solver);
  CsvWriter balance(options.output_dir / "balance.csv", {balance_columns.begin(), balance_columns.end()});
  StepRecord before = solver.initial();
  solver.on_step([&](const StepRecord& r) {
    balance.write_row(balance_row(r, before));
    before = r;
    if (probe_writer) probe_writer->write(solver);
  });
  fields.write(solver);
  double next_output = interval;
  const auto wall0 = std::chrono::steady_clock::now();
  long steps = 0;
  bool stopped = false;
  while (solver.time() < end_time * (1.0 - 1e-12) && !stopped) {
    const double dT = std::min({window, end_time - solver.time(), next_output - solver.time()});
    const auto rep = solver.advance(solver.time(), dT);
    steps += rep.steps;
    stopped = stop_requested();  // Ctrl-C / SIGTERM: this window was the last; its snapshot is written
    if (stopped || solver.time() >= next_output * (1.0 - 1e-12) || solver.time() >= end_time * (1.0 - 1e-12)) {
      fields.write(solver);
      next_output += interval;
      const auto& tot = solver.totals();
      spdlog::info("t = {:.6g} s: {} steps, Courant {:.3g}, dt {:.3g} s, mass in/out {:.6g}/{:.6g} kg, "
                   "energy imbalance {:.3e} J",
                   solver.time(), steps, rep.max_courant, rep.max_dt_s, tot.mass.in, tot.mass.out,
                   tot.energy.imbalance(solver.initial().energy.stored));
    }
  }
  solver.report_capped_solves();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  spdlog::info("{} {} steps in {:.3g} s ({:.3g} cell-steps/s); results in {}", stopped ? "stopped after" : "done:", steps, wall,
               static_cast<double>(steps) * static_cast<double>(solver.cells().cell_count()) / wall,
               options.output_dir.string());
  return stopped ? stopped_exit_status : 0;
}

}  // namespace kiln::fluid
