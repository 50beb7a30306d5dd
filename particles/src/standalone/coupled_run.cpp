// The coupled run mode: kiln-particles as the coupling controller of a two-way coupled run.
//
// Binds the bridge ([coupling]), offers exactly the fields the scene's models need
// (coupling/exchange_fields.hpp), accepts the fluid and its cells, then per window [t, t + dT]:
//   serial:   WINDOW, receive the gas at t, advance the particles, send the sources of the window
//   parallel: WINDOW + the sources of the previous window, receive the gas, advance the particles
// Advancing: the DEM sub-steps ([dem] time_step_s) with the drag recomputed at every sub-step from
// the particle's velocity and the window's gas; without [dem] the particles stay where [particles]
// puts them (one sub-step of dT). Then the thermal core over the window with the gas interpolated to
// each particle (slip averaged over the sub-steps) and the DEM's contact heat.
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>
#include <optional>
#include <spdlog/spdlog.h>

#include "coupling/exchange_fields.hpp"
#include "dem/snapshot_writer.hpp"
#include "drag/drag_law.hpp"
#include "kiln/bridge/controller.hpp"
#include "kiln/bridge/scene_settings.hpp"
#include "kiln/log/phase_clock.hpp"
#include "kiln/log/progress.hpp"
#include "kiln/log/stop_request.hpp"
#include "standalone/coupled_books.hpp"
#include "standalone/coupled_restart.hpp"
#include "standalone/dem_step_check.hpp"
#include "standalone/drying_output.hpp"
#include "standalone/run_modes.hpp"
#include "standalone/run_output.hpp"
#include "standalone/run_settings.hpp"

namespace kiln::particles {

namespace {

constexpr double ledger_tolerance = 1e-8;  // relative; issue 6: "closure within 1e-8 relative"

struct DragSetup {
  std::unique_ptr<DragLaw> law;
  coupling::DragOptions options;
};

DragSetup drag_from_scene(const SceneFile& scene) {
  DragSetup s;
  const auto t = scene.optional_table("drag");
  if (!t) return s;
  s.options.pressure_gradient_force = t->boolean_or("pressure_gradient_force", false);
  s.options.min_porosity = t->number_or("min_porosity", 0.3, Range::open(0.0, 1.0));
  s.law = select<DragLaw>(drag_laws(), "drag", *t);
  s.options.law = s.law.get();
  return s;
}

std::string field_list(const std::vector<bridge::FieldSpec>& fields) {
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : ", ") + f.name;
  return out.empty() ? "none" : out;
}

// Explicit drag is stable while dt beta / m < 1 (the relaxation time m / beta exceeds the step).
void check_drag_step(const CoupledParticles& p, const coupling::WindowCoupling& wc, double dt) {
  const auto& beta = wc.last_beta();
  if (!p.dem || beta.empty()) return;
  for (std::size_t i = 0; i < beta.size(); ++i) {
    const double m = p.dem->system->mass(i);
    if (dt * beta[i] > m)
      throw std::runtime_error(fmt::format("explicit drag is unstable: particle {} has the drag relaxation time m/beta = "
                                           "{:.3e} s below the DEM step {:.3e} s; reduce [dem] time_step_s",
                                           i, m / beta[i], dt));
  }
}

struct Pending {  // parallel scheme: the sources of the previous window
  bridge::Outbox outbox;
  coupling::SentTotals sent;
  coupling::ParticleTotals exchanged;
};

// Pending in a restart file: the outbox's fields ("field:NAME") and both totals.
restart::Arrays saved(Pending& p) {
  restart::Arrays a{{"sent", to_values(p.sent)}, {"exchanged", to_values(p.exchanged)}};
  for (const auto& f : p.outbox.fields()) {
    const auto v = p.outbox[f.name];
    a["field:" + f.name] = {v.begin(), v.end()};
  }
  return a;
}

Pending pending_from(const restart::Arrays& a, bridge::Outbox outbox) {
  Pending p{std::move(outbox), {}, {}};
  from_values(restart::take(a, "sent", to_values(p.sent).size()), p.sent);
  from_values(restart::take(a, "exchanged", to_values(p.exchanged).size()), p.exchanged);
  for (const auto& f : p.outbox.fields()) p.outbox.set(f.name, restart::take(a, "field:" + f.name, p.outbox[f.name].size()));
  return p;
}

// [run] stop_after_windows: a stop on request after that many windows from t = 0, as if Ctrl-C had
// come in that window (tests stop a run at a known window with it; 0: never).
long stop_after_windows(const SceneFile& scene) {
  return scene.table("run").integer_or("stop_after_windows", 0, Range::non_negative());
}

class Outputs {
 public:
  /// `append`: a continued run adds to the files of the run it continues.
  Outputs(const RunOptions& o, const CoupledParticles& p, const DryingOutputSettings& s, bool append) {
    if (p.moving()) snapshots_.emplace(o.output_dir, "particles", append);
    if (p.thermal) {
      summary_.emplace(o.output_dir, append);
      if (!p.moving()) {
        series_.emplace(o.output_dir, *p.thermal, s.particle_series, s.stride, append);
        if (append) return;
        std::vector<Vec3> x, v;
        std::vector<double> d, xyz;
        p.gather(x, v, d);
        for (const Vec3& xi : x) xyz.insert(xyz.end(), {xi.x, xi.y, xi.z});
        series_->write_positions(xyz);
      }
    }
  }
  void write(double t, const CoupledParticles& p, const GasSample& gas, double evaporated, double interval) {
    if (summary_) summary_->write(t, *p.thermal, gas, evaporated, interval);
    if (series_) series_->write(t, *p.thermal, gas);
    if (!snapshots_) return;
    std::vector<dem::SnapshotField> extra;
    if (p.thermal && p.thermal->has_drying()) {
      const auto m = p.thermal->moisture_kg();
      std::vector<double> wb(p.size());
      for (std::size_t i = 0; i < wb.size(); ++i) wb[i] = wet_basis(*p.thermal, i);
      extra.push_back({"moisture_kg", std::vector<double>(m.begin(), m.end())});
      extra.push_back({"moisture_wet_basis", std::move(wb)});
    }
    snapshots_->write(*p.dem->system, extra);
  }

 private:
  std::optional<dem::SnapshotWriter> snapshots_;
  std::optional<DryingSummary> summary_;
  std::optional<ParticleSeries> series_;
};

GasSample mean_gas(std::span<const GasSample> g) {
  GasSample m{0, 0, 0, 0, 0};
  if (g.empty()) return GasSample{};
  for (const auto& s : g) {
    m.temperature_K += s.temperature_K / static_cast<double>(g.size());
    m.vapour_mass_fraction += s.vapour_mass_fraction / static_cast<double>(g.size());
  }
  return m;
}

OutletTotals outlet_totals(const CoupledParticles& p) {
  OutletTotals o;
  if (!p.dem) return o;
  for (const auto& out : p.dem->outlets) {
    o.count += static_cast<double>(out.count);
    o.mass_kg += out.mass_kg;
    o.water_kg += out.water_kg;
    o.enthalpy_J += out.enthalpy_J;
  }
  return o;
}

double wall_heat_out(const CoupledParticles& p) {
  double q = 0;
  if (p.dem)
    for (double w : p.dem->system->wall_heat_out_J()) q += w;
  return q;
}

}  // namespace

int run_coupled(const SceneFile& scene, const RunOptions& options) {
  const auto run = RunSettings::from_scene(scene);
  CoupledParticles particles = CoupledParticles::from_scene(scene);
  auto drag = drag_from_scene(scene);
  auto zones = zones_from_scene(scene);
  if (!zones.empty() && !particles.thermal)
    scene.root().fail("zones", "zone curves show moisture and temperature: they need a thermal model");
  const auto output_settings = DryingOutputSettings::from_scene(scene);
  const auto coupling_scene = bridge::CouplingScene::from_scene(scene, options.output_dir);
  const long windows_per_restart = restart::windows_per_restart(scene.table("run"), run.window_s);
  const long stop_after = stop_after_windows(scene);
  scene.check_unread(SceneTables::fluid_only());
  std::optional<CoupledRestart> restored;
  if (!options.continue_from.empty()) restored = read_coupled_restart(options.continue_from);
  const long first_window = restored ? restored->at.window : 0;
  const double t_first = static_cast<double>(first_window) * run.window_s;
  if (restored && std::abs(restored->at.time_s - t_first) > 1e-9 * std::max(1.0, t_first))
    throw std::runtime_error(fmt::format("{} continues window {} at t = {:.9g} s, but with [run] window_s = {:g} s "
                                         "that window starts at {:.9g} s: window_s changed since",
                                         options.continue_from.string(), first_window, restored->at.time_s, run.window_s,
                                         t_first));

  ThermalCore* thermal = particles.thermal ? &*particles.thermal : nullptr;
  if (restored && !particles.dem) particles.restore_fixed(restored->fixed_xyz);
  if (restored && thermal) thermal->restore(restored->thermal);
  const coupling::ModelNeeds needs{drag.law != nullptr, drag.options.pressure_gradient_force,
                                   thermal && thermal->has_gas_heat_transfer(), thermal && thermal->has_drying()};
  const bool gas_thermal = needs.gas_heat || needs.drying;
  const auto offer = coupling::particle_offer(needs);
  const double dt_dem = particles.dem ? particles.dem->system->settings().time_step_s : run.window_s;
  const long steps = particles.dem ? dem_steps_per_window(scene, run.window_s, dt_dem) : 1;
  std::optional<DemStepCheck> check_step;
  if (particles.dem) {
    if (!particles.dem->restart_from.empty())
      scene.table("dem").fail("restart_from", "a coupled run continues from its own particles_restart.h5 "
                                                "and fluid_restart.h5: ./kiln run SCENE --out DIR --continue");
    if (options.threads > 0) particles.dem->system->set_threads(options.threads);
    if (restored && restored->dem) {
      particles.dem->system->restore(std::move(*restored->dem), true);
      dem::apply_scene_extras(*particles.dem, restored->dem_extras);
    } else {
      particles.insert(0.0, 0.0, [](std::size_t, std::size_t) {});
    }
    check_step.emplace(scene, *particles.dem->system);
    (*check_step)();
  }
  spdlog::info("coupled: {} particles, {} windows of {:.4g} s, {} sub-steps each; offers writes [{}], reads [{}]",
               particles.size(), run.windows(), run.window_s, steps, field_list(offer.writes), [&] {
                 std::vector<bridge::FieldSpec> r;
                 for (const auto& f : offer.reads) r.push_back(f.field);
                 return field_list(r);
               }());
  if (options.check_only) {
    spdlog::info("scene is valid: {}", options.scene_file.string());
    return 0;
  }
  if (options.threads > 0) omp_set_num_threads(options.threads);
  prepare_output_dir(options);

  bridge::Controller controller(coupling_scene.controller("kiln-particles", KILN_VERSION));
  spdlog::info("waiting for the fluid on {} ({} scheme)", controller.endpoint(),
               coupling_scene.scheme == bridge::Scheme::serial ? "serial" : "parallel");
  controller.accept(offer);
  spdlog::info("fluid attached: {}; exchanged: particles -> fluid [{}], fluid -> particles [{}]",
               controller.peer().describe(), field_list(controller.schema().controller_writes),
               field_list(controller.schema().fluid_writes));
  const auto locator = coupling::make_locator(controller.cells());
  coupling::WindowCoupling wc(*locator, drag.options);

  Outputs outputs(options, particles, output_settings, restored.has_value());
  CoupledBooks books(options.output_dir, thermal, std::move(zones), restored.has_value());
  std::vector<Vec3> x, v, force;
  std::vector<double> d;
  std::vector<GasSample> samples;
  GasSample shown_gas;
  double evaporated = 0, last_output = 0;
  if (restored) {
    books.restore(restored->books);
    evaporated = restored->evaporated_kg;
    last_output = restored->last_output_s;
  } else {
    outputs.write(0.0, particles, shown_gas, 0.0, 0.0);
    if (thermal) {
      particles.gather(x, v, d);
      books.write_zones(0.0, x, *thermal, 0.0);
    }
  }

  outlets::ThermalView view;
  if (thermal) {
    view.temperature_K = [&](std::size_t i) { return thermal->temperature_K()[i]; };
    view.enthalpy_J = [&](std::size_t i) { return thermal->enthalpy_J(i); };
    if (thermal->has_drying()) view.water_kg = [&](std::size_t i) { return thermal->moisture_kg()[i]; };
  }
  auto remove = [&](std::size_t i) {
    if (thermal) {
      books.thermal()->record_removal(*thermal, i);
      thermal->swap_remove(i);
    }
    particles.dem->system->swap_remove(i);
    wc.swap_remove(i);
  };
  auto added = [&](std::size_t first, std::size_t count) {
    wc.append(count);
    if (thermal)
      for (std::size_t i = first; i < first + count; ++i) books.thermal()->record_insertion(*thermal, i);
  };

  const bool parallel = controller.schema().scheme == bridge::Scheme::parallel;
  std::optional<Pending> pending;
  restart::Arrays pending_saved;  // pending as it was before it went out (a fluid that aborts leaves it unsent)
  if (restored && !parallel && restored->pending)
    throw std::runtime_error(fmt::format("{} was written by a parallel run: continue it with [coupling] scheme = "
                                         "\"parallel\"", options.continue_from.string()));
  if (parallel && restored) {
    if (!restored->pending)
      throw std::runtime_error(fmt::format("{} was written by a serial run: continue it with [coupling] scheme = "
                                           "\"serial\"", options.continue_from.string()));
    pending = pending_from(*restored->pending, controller.outbox());
  } else if (parallel) {  // the first window's "previous sources": the solid fraction of the initial positions
    pending.emplace();
    pending->outbox = controller.outbox();
    particles.gather(x, v, d);
    if (pending->outbox.has("solid_volume_fraction"))
      pending->outbox.set("solid_volume_fraction", coupling::solid_fraction(*locator, x, d));
  }
  // Where the run stands at a window boundary, for particles_restart.h5 (see coupled_restart.hpp).
  auto save_restart = [&](long next_window, double t_at) {
    CoupledRestart r;
    r.at = {next_window, t_at};
    r.regular_output_s = last_output;
    r.evaporated_kg = evaporated;
    r.last_output_s = last_output;
    if (particles.dem) {
      r.dem = particles.dem->system->state();
      r.dem_extras = dem::scene_extras(*particles.dem);
    }
    r.fixed_xyz = particles.fixed_xyz();
    if (thermal) r.thermal = thermal->saved();
    r.books = books.saved();
    if (parallel) r.pending = pending_saved.empty() ? saved(*pending) : pending_saved;
    write_coupled_restart(options.output_dir / "particles_restart.h5", r);
    spdlog::info("particles_restart.h5: window {} at t = {:.6g} s", next_window, t_at);
  };
  log::Progress progress(run.end_time_s, "coupled");
  progress.continues_from(t_first);
  // Wall time by phase (logged at the end as "timing: ..."): bridge = sending, receiving and waiting
  // for the fluid; coupling = locating particles, sampling the gas, drag and the source fields.
  enum Phase : std::size_t { kDem, kDrying, kCoupling, kBridge, kOutput };
  log::PhaseClock clock({"dem", "drying", "coupling", "bridge", "output"});
  const long windows = run.windows();
  // Ctrl-C / SIGTERM (the runner passes Ctrl-C to the controller only): end after this window with
  // its outputs and GOODBYE, which ends the fluid cleanly. A fluid stopped by a signal of its own
  // aborts at the next WINDOW instead; that ends this side with the fluid named.
  install_stop_handlers();
  std::optional<double> stopped_at;
  long done = windows;
  for (long w = first_window; w < windows; ++w) {
    const double t = static_cast<double>(w) * run.window_s;
    const double dT = std::min(run.window_s, run.end_time_s - t);
    const long n_steps = particles.dem ? dem_steps_per_window(scene, dT, dt_dem) : 1;
    const double dt = particles.dem ? dt_dem : dT;
    clock.lap(kOutput);
    controller.begin_window({static_cast<std::uint64_t>(w), t, dT, 0});
    if (parallel) {
      pending_saved = saved(*pending);
      controller.send(std::move(pending->outbox));
    }
    const bridge::Fields gas = [&] {
      try {
        return controller.receive();
      } catch (const bridge::BridgeError& e) {
        // A fluid stopped by its own signal aborts here, at t: both sides write their restart at t.
        if (e.code() == bridge::ErrorCode::peer_aborted) save_restart(w, t);
        throw;
      }
    }();
    if (parallel && w > 0) books.add_sent(pending->sent, pending->exchanged);
    clock.lap(kBridge);
    const auto gas_cells = coupling::gas_on_cells(gas);
    particles.gather(x, v, d);
    wc.begin_window(gas_cells, x, d, n_steps);
    clock.lap(kCoupling);
    for (long k = 0; k < n_steps; ++k) {
      particles.insert(t + static_cast<double>(k) * dt, dt, added);
      if (check_step) (*check_step)();
      particles.gather(x, v, d);
      force.resize(x.size());
      clock.lap(kDem);
      wc.substep(x, v, d, dt, force);
      clock.lap(kCoupling);
      if (!particles.dem) continue;
      if (k == 0) check_drag_step(particles, wc, dt);
      auto& sys = *particles.dem->system;
      for (std::size_t i = 0; i < x.size(); ++i) sys.set_external_force(i, force[i]);
      sys.step();
      outlets::remove_departed(sys, particles.dem->outlets, view, remove);
      if (k % 64 == 63) controller.progress(static_cast<double>(k + 1) / static_cast<double>(n_steps));
      clock.lap(kDem);
    }
    if (thermal) {
      std::vector<double> contact_heat;
      if (particles.dem && particles.dem->system->has_contact_heat()) contact_heat = particles.dem->system->take_heat_W(dT);
      samples.assign(thermal->size(), GasSample{});
      if (gas_thermal) wc.gas_samples(samples);
      clock.lap(kCoupling);
      thermal->advance(t, dT, gas_thermal ? std::span<const GasSample>(samples) : std::span<const GasSample>{},
                       contact_heat);
      clock.lap(kDrying);
      if (gas_thermal) wc.add_exchange(thermal->exchange());
      particles.sync_dem();
      for (double m : thermal->exchange().vapour_released_kg) evaporated += m;
      shown_gas = mean_gas(samples);
    }
    books.add_window(wc.totals(), thermal);
    bridge::Outbox out = controller.outbox();
    const auto sent = coupling::write_sources(wc, dT, gas_cells.velocity, out);
    clock.lap(kCoupling);
    if (parallel) {
      pending = Pending{std::move(out), sent, wc.totals()};
      pending_saved.clear();
    } else {
      controller.send(std::move(out));
      books.add_sent(sent, wc.totals());
      clock.lap(kBridge);
    }
    particles.gather(x, v, d);
    if (thermal) books.add_zone_vapour(x, *thermal);
    books.write_ledger_row(t + dT, thermal, wall_heat_out(particles), outlet_totals(particles));
    const bool stopping = stop_requested() || w + 1 == stop_after;
    const bool regular = (w + 1) % run.windows_per_output() == 0 || w + 1 == windows;
    // A stop between output times writes a row of its own; the restart holds the books without it,
    // so that a continued run (which drops that row) writes the rows an uninterrupted run does.
    if (stopping && !regular) save_restart(w + 1, t + dT);
    if (regular || stopping) {
      outputs.write(t + dT, particles, shown_gas, evaporated, t + dT - last_output);
      if (thermal) books.write_zones(t + dT, x, *thermal, t + dT - last_output);
      evaporated = 0;
      last_output = t + dT;
    }
    if ((stopping && regular) || (!stopping && windows_per_restart > 0 && (w + 1) % windows_per_restart == 0)) {
      save_restart(w + 1, t + dT);
      if (thermal) thermal->restart_integrators();  // so that a run continued from here integrates as this one
    }
    progress.update(t + dT, w + 1 - first_window);
    if (stopping) {
      stopped_at = t + dT;
      done = w + 1;
      break;
    }
  }
  clock.lap(kOutput);
  controller.finish();
  clock.lap(kBridge);
  progress.finish(stopped_at.value_or(run.end_time_s), done - first_window);
  spdlog::info("{}", clock.summary(run.end_time_s));
  if (locator->outside_count() > 0)
    spdlog::warn("{} particle positions lay outside the fluid's cells and were mapped onto the boundary cells",
                 locator->outside_count());
  spdlog::info("books: {}", books.closure_summary(thermal));
  if (const auto verdict = books.verdict(thermal, ledger_tolerance); !verdict.empty()) {
    spdlog::error("{}", verdict);
    return 3;
  }
  if (stopped_at) {
    spdlog::warn("stopped on request after {} windows at t = {:.6g} s; the outputs hold every row up to here", done,
                 *stopped_at);
    return stopped_exit_status;
  }
  spdlog::info("results in {}", options.output_dir.string());
  return 0;
}

}  // namespace kiln::particles
