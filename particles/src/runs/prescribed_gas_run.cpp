// The prescribed_gas run mode: particles without motion in a uniform gas (the drying core alone).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <stdexcept>
#include <vector>

#include "kiln/log/progress.hpp"
#include "kiln/log/stop_request.hpp"
#include "runs/drying_output.hpp"
#include "runs/particle_batch.hpp"
#include "runs/prescribed_gas.hpp"
#include "runs/run_modes.hpp"
#include "runs/run_settings.hpp"
#include "runs/run_output.hpp"
#include "runs/thermal_ledger.hpp"

namespace kiln::particles {

namespace {

constexpr double ledger_tolerance = 1e-9;  // relative; issue 2: "closes to 1e-9 relative"

// Particles are stored in order of a drying-time proxy (d^2 X: film-limited drying removes ~d^3 X
// of water at a rate ~d), so that each integrator batch holds particles that dry out together and
// one restart per window serves several of them (bench/drying/README.md).
void fill_particles(const SceneFile& scene, const ParticleBatch& batch, ThermalCore& core) {
  auto specs = batch.draw();
  std::ranges::stable_sort(specs, {}, [](const ParticleSpec& s) { return s.diameter_m * s.diameter_m * s.moisture_dry_basis; });
  for (const auto& spec : specs) append_particle(scene, core, spec);
}

double evaporated_in_window(const ThermalCore& core) {
  double sum = 0;
  for (double m : core.exchange().vapour_released_kg) sum += m;
  return sum;
}

void log_evaporated(const ThermalCore& core) {
  std::size_t gone = 0;
  for (std::size_t i = 0; i < core.size(); ++i) gone += core.evaporated(i) ? 1 : 0;
  if (gone > 0)
    spdlog::info("{} of {} droplets evaporated completely (regime 3 in particles.h5; summary.csv counts and averages "
                 "the particles left)", gone, core.size());
}

}  // namespace

int run_prescribed_gas(const SceneFile& scene, const RunOptions& options) {
  const auto settings = RunSettings::from_scene(scene);
  const auto gas = PrescribedGas::from_scene(scene);
  ThermalCore core(scene);
  const ParticleBatch batch(scene, moisture_keys(&core));
  const auto output_settings = DryingOutputSettings::from_scene(scene);
  scene.check_unread(SceneTables::fluid_only());
  spdlog::info("{} particles, {} windows of {:.4g} s", batch.size(), settings.windows(), settings.window_s);
  if (options.check_only) {
    (void)check_particles(scene, batch, &core);
    spdlog::info("scene is valid: {}", options.scene_file.string());
    return 0;
  }
  fill_particles(scene, batch, core);
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const auto folder = prepare_output_dir(options);
  DryingOutput output(options.output_dir, core, output_settings);
  ThermalLedger ledger(core);
  output.write(0.0, core, gas.at(0.0), 0.0, 0.0, ledger);

  std::vector<GasSample> samples(core.size());
  log::Progress progress(settings.end_time_s, "prescribed gas");
  double evaporated = 0, last_output = 0;
  const long windows = settings.windows();
  install_stop_handlers();
  for (long w = 0; w < windows; ++w) {
    const double t = static_cast<double>(w) * settings.window_s;
    const double dt = std::min(settings.window_s, settings.end_time_s - t);
    std::fill(samples.begin(), samples.end(), gas.at(t));
    core.advance(t, dt, samples, {});
    ledger.add_window(core);
    evaporated += evaporated_in_window(core);
    const bool stopping = stop_requested();
    const bool last = w + 1 == windows || stopping;
    if ((w + 1) % settings.windows_per_output() == 0 || last) {
      output.write(t + dt, core, gas.at(t + dt), evaporated, t + dt - last_output, ledger);
      evaporated = 0;
      last_output = t + dt;
    }
    progress.update(t + dt, w + 1);
    if (stopping) {
      spdlog::warn("stopped on request at t = {:.6g} s; the outputs hold every row up to here", t + dt);
      return stopped_exit_status;
    }
  }
  progress.finish(settings.end_time_s, windows);
  log_evaporated(core);
  const auto stats = core.integration_stats();
  spdlog::info("integrator work: {} steps, {} right-hand sides, {} Jacobians, {} restarts, {} root stops",
               stats.steps, stats.rhs_evaluations, stats.jacobian_evaluations, stats.restarts, stats.root_stops);
  const auto closure = ledger.close(core);
  spdlog::info("ledger: energy closes to {:.2e} relative, water to {:.2e} relative",
               closure.energy_relative_residual(), closure.water_relative_residual());
  if (const auto verdict = closure.verdict(ledger_tolerance); !verdict.empty()) {
    spdlog::error("{}", verdict);
    return 3;
  }
  spdlog::info("results in {}", options.output_dir.string());
  return 0;
}

}  // namespace kiln::particles
