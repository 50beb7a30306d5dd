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
#include "kiln/io/output_error.hpp"
#include "kiln/log/phase_clock.hpp"
#include "kiln/log/progress.hpp"
#include "kiln/log/stop_request.hpp"
#include "runs/coupled_books.hpp"
#include "runs/coupled_restart.hpp"
#include "runs/dem_step_check.hpp"
#include "runs/drying_output.hpp"
#include "runs/run_modes.hpp"
#include "runs/run_output.hpp"
#include "runs/run_settings.hpp"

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

// The heat the walls gave, for the wall heat book: only when the DEM computes contact heat.
std::optional<double> walls_gave(const CoupledParticles& p) {
  if (!p.dem || !p.dem->system->has_contact_heat()) return std::nullopt;
  return wall_heat_out(p);
}

// [[zones]], which need a thermal model (their curves are moisture and temperature).
std::vector<Zone> checked_zones(const SceneFile& scene, bool thermal) {
  auto zones = zones_from_scene(scene);
  if (!zones.empty() && !thermal)
    scene.root().fail("zones", "zone curves show moisture and temperature: they need a thermal model");
  return zones;
}

[[noreturn]] void refuse_other_scheme(const std::filesystem::path& restart_file, std::string_view written_by) {
  throw std::runtime_error(fmt::format("{} was written by a {} run: continue it with [coupling] scheme = \"{}\"",
                                       restart_file.string(), written_by, written_by));
}

// One coupled run, from the scene to the verdict of the books. The constructor reads the scene and
// any restart file (all before the fluid attaches, so that --check needs no fluid); execute()
// attaches the fluid and runs the windows, each as receive, advance (DEM, then the thermal core),
// send, and close (ledger row, outputs, restart points, stop).
class CoupledRun {
 public:
  CoupledRun(const SceneFile& scene, const RunOptions& options);
  CoupledRun(const CoupledRun&) = delete;  // callbacks hold `this`
  CoupledRun& operator=(const CoupledRun&) = delete;
  /// Logs the particles, windows and exchanged fields; returns false for --check (nothing to run).
  bool log_plan() const;
  /// The exit status: 0, 3 when the books do not close, stopped_exit_status on a stop on request.
  int execute();

 private:
  // before the fluid attaches
  void check_continued_window() const;
  void start_particles();
  // after it attaches
  void attach();
  void check_block(const bridge::CartesianBlock& block) const;
  void start_books();
  void start_pending();
  // one window
  bool run_window(long w);  // true: stop after it
  struct WindowSpan {
    double t, dT;  // s: start and length of a window (the last one may be shorter)
    [[nodiscard]] double end() const { return t + dT; }
  };
  [[nodiscard]] WindowSpan window_span(long w) const;
  bridge::Fields receive_gas(long w, double t);
  void advance_dem(double t, long n_steps, double dt);
  void advance_thermal(double t, double dT);
  void send_sources(double dT, std::span<const double> gas_velocity);
  bool close_window(long w, double t, double dT);
  void save_restart(long next_window, double t_at);
  void remove_particle(std::size_t i);
  void particles_added(std::size_t first, std::size_t count);
  int finish(double simulated_s);  // simulated_s: the time this process ran (for the timing line)

  // Wall time by phase (logged at the end as "timing: ..."): bridge = sending, receiving and waiting
  // for the fluid; coupling = locating particles, sampling the gas, drag and the source fields.
  enum Phase : std::size_t { kDem, kDrying, kCoupling, kBridge, kOutput };

  const SceneFile& scene_;
  const RunOptions& options_;
  RunSettings run_;
  CoupledParticles particles_;
  ThermalCore* thermal_;
  DragSetup drag_;
  std::vector<Zone> zones_;
  DryingOutputSettings output_settings_;
  bridge::CouplingScene coupling_scene_;
  long windows_per_restart_, stop_after_;
  std::optional<CoupledRestart> restored_;
  long first_window_ = 0;
  bool gas_thermal_;
  bridge::FieldOffer offer_;
  double dt_dem_;
  long steps_per_window_ = 1;  // DEM sub-steps of a whole window (1 without DEM)
  std::optional<DemStepCheck> check_step_;
  outlets::ThermalView view_;

  std::optional<bridge::Controller> controller_;
  std::unique_ptr<coupling::CellLocator> locator_;
  std::optional<coupling::WindowCoupling> wc_;
  std::optional<Outputs> outputs_;
  std::optional<CoupledBooks> books_;
  bool parallel_ = false;
  std::optional<Pending> pending_;
  restart::Arrays pending_saved_;  // pending as it was before it went out (a fluid that aborts leaves it unsent)

  std::vector<Vec3> x_, v_, force_;
  std::vector<double> d_;
  std::vector<GasSample> samples_;
  GasSample shown_gas_;
  double evaporated_ = 0, last_output_ = 0;
  double contact_heat_gross_J_ = 0;  // of the window just computed
  log::PhaseClock clock_{{"dem", "drying", "coupling", "bridge", "output"}};
};

CoupledRun::CoupledRun(const SceneFile& scene, const RunOptions& options)
    : scene_(scene),
      options_(options),
      run_(RunSettings::from_scene(scene)),
      particles_(CoupledParticles::from_scene(scene, options.check_only)),
      thermal_(particles_.thermal ? &*particles_.thermal : nullptr),
      drag_(drag_from_scene(scene)),
      zones_(checked_zones(scene, thermal_ != nullptr)),
      output_settings_(DryingOutputSettings::from_scene(scene)),
      coupling_scene_(bridge::CouplingScene::from_scene(scene, options.output_dir)),
      windows_per_restart_(restart::windows_per_restart(scene.table("run"), run_.window_s)),
      stop_after_(stop_after_windows(scene)),
      gas_thermal_(thermal_ && (thermal_->has_gas_heat_transfer() || thermal_->has_drying())),
      offer_(coupling::particle_offer(drag_.options, thermal_ ? thermal_->exchanged_fields() : bridge::FieldUse{})),
      dt_dem_(particles_.dem ? particles_.dem->system->settings().time_step_s : run_.window_s) {
  scene.check_unread(SceneTables::fluid_only());
  if (coupling_scene_.fluid_code == "kiln-fluid")
    if (const auto box = kiln_fluid_grid_box(scene)) particles_.check_inside(scene, box->first, box->second, "the fluid's cells");
  if (!options.continue_from.empty()) {
    restored_ = read_coupled_restart(options.continue_from);
    first_window_ = restored_->at.window;
    check_continued_window();
  }
  if (restored_ && !particles_.dem) particles_.restore_fixed(restored_->fixed_xyz);
  if (restored_ && thermal_) thermal_->restore(restored_->thermal);
  steps_per_window_ = particles_.dem ? dem_steps_per_window(scene, run_.window_s, dt_dem_) : 1;
  if (particles_.dem) start_particles();
  if (thermal_) {
    view_.temperature_K = [this](std::size_t i) { return thermal_->temperature_K()[i]; };
    view_.enthalpy_J = [this](std::size_t i) { return thermal_->enthalpy_J(i); };
    if (thermal_->has_drying()) view_.water_kg = [this](std::size_t i) { return thermal_->moisture_kg()[i]; };
  }
}

void CoupledRun::check_continued_window() const {
  const double t_first = static_cast<double>(first_window_) * run_.window_s;
  if (std::abs(restored_->at.time_s - t_first) > 1e-9 * std::max(1.0, t_first))
    throw std::runtime_error(fmt::format("{} continues window {} at t = {:.9g} s, but with [run] window_s = {:g} s "
                                         "that window starts at {:.9g} s: window_s changed since",
                                         options_.continue_from.string(), first_window_, restored_->at.time_s,
                                         run_.window_s, t_first));
}

// The DEM particles: restored from the restart file, or inserted at t = 0; then the step check.
void CoupledRun::start_particles() {
  auto& dem = *particles_.dem;
  if (!dem.restart_from.empty())
    scene_.table("dem").fail("restart_from", "a coupled run continues from its own particles_restart.h5 "
                                             "and fluid_restart.h5: ./kiln run SCENE --out DIR --continue");
  if (options_.threads > 0) dem.system->set_threads(options_.threads);
  if (restored_ && restored_->dem) {
    dem.system->restore(std::move(*restored_->dem), true);
    dem::apply_scene_extras(dem, restored_->dem_extras);
  } else {
    particles_.insert(0.0, 0.0, [](std::size_t, std::size_t) {});
  }
  check_step_.emplace(scene_, *dem.system);
  (*check_step_)();
}

bool CoupledRun::log_plan() const {
  std::vector<bridge::FieldSpec> reads;
  for (const auto& f : offer_.reads) reads.push_back(f.field);
  spdlog::info("coupled: {} particles, {} windows of {:.4g} s, {} sub-steps each; offers writes [{}], reads [{}]",
               particles_.size(), run_.windows(), run_.window_s, steps_per_window_, field_list(offer_.writes), field_list(reads));
  if (!options_.check_only) return true;
  spdlog::info("scene is valid: {}", options_.scene_file.string());
  return false;
}

void CoupledRun::attach() {
  // For a fluid code that is not kiln-fluid: the scene's [coupling] without a TOML parser (C API).
  bridge::write_fluid_settings_file(options_.output_dir / bridge::fluid_settings_file_name,
                                    coupling_scene_.fluid_settings_file());
  controller_.emplace(coupling_scene_.controller("kiln-particles", KILN_VERSION));
  spdlog::info("waiting for the fluid on {} ({} scheme)", controller_->endpoint(),
               coupling_scene_.scheme == bridge::Scheme::serial ? "serial" : "parallel");
  controller_->accept(offer_);
  spdlog::info("fluid attached: {}; exchanged: particles -> fluid [{}], fluid -> particles [{}]",
               controller_->peer().describe(), field_list(controller_->schema().controller_writes),
               field_list(controller_->schema().fluid_writes));
  if (const auto* block = std::get_if<bridge::CartesianBlock>(&controller_->cells())) check_block(*block);
  locator_ = coupling::make_locator(controller_->cells());
  wc_.emplace(*locator_, drag_.options, thermal_ ? coupling::default_thermal_samples : 0);
  parallel_ = controller_->schema().scheme == bridge::Scheme::parallel;
}

// The block the fluid announced must hold gas, and hold it where the fixed particles are: both are
// scene errors (exit status 2), of the fluid's scene or of this one, not failures of the run.
void CoupledRun::check_block(const bridge::CartesianBlock& block) const {
  const std::string peer = controller_->peer().describe();
  if (std::ranges::all_of(block.solid, [](std::uint8_t s) { return s != 0; }))
    throw SceneError({options_.scene_file.string(), 0},
                     fmt::format("all {} cells {} announced are solid: no fluid cell is left for the gas; check the "
                                 "fluid's solid regions", block.solid.size(), peer));
  const Vec3 lo{block.origin[0], block.origin[1], block.origin[2]};
  const Vec3 size{block.spacing[0] * static_cast<double>(block.counts[0]),
                  block.spacing[1] * static_cast<double>(block.counts[1]),
                  block.spacing[2] * static_cast<double>(block.counts[2])};
  particles_.check_inside(scene_, lo, lo + size, fmt::format("the cells {} announced", peer));
}

// The output files and books: appended to when continuing, else started with the row at t = 0.
void CoupledRun::start_books() {
  const bool append = restored_.has_value();
  outputs_.emplace(options_, particles_, output_settings_, append);
  books_.emplace(options_.output_dir, thermal_, std::move(zones_), append);
  if (restored_) {
    books_->restore(restored_->books);
    evaporated_ = restored_->evaporated_kg;
    last_output_ = restored_->last_output_s;
    return;
  }
  outputs_->write(0.0, particles_, shown_gas_, 0.0, 0.0);
  if (!thermal_) return;
  particles_.gather(x_, v_, d_);
  books_->write_zones(0.0, x_, *thermal_, 0.0);
}

// Parallel scheme: the sources that go out with the first WINDOW, restored or (at t = 0) the solid
// fraction of the initial positions. A restart file of the other scheme is refused.
void CoupledRun::start_pending() {
  if (restored_ && !parallel_ && restored_->pending) refuse_other_scheme(options_.continue_from, "parallel");
  if (!parallel_) return;
  if (restored_) {
    if (!restored_->pending) refuse_other_scheme(options_.continue_from, "serial");
    pending_ = pending_from(*restored_->pending, controller_->outbox());
    return;
  }
  pending_.emplace();
  pending_->outbox = controller_->outbox();
  particles_.gather(x_, v_, d_);
  if (pending_->outbox.has(bridge::FieldId::solid_volume_fraction))
    pending_->outbox.set(bridge::FieldId::solid_volume_fraction, coupling::solid_fraction(*locator_, x_, d_));
}

int CoupledRun::execute() {
  if (options_.threads > 0) omp_set_num_threads(options_.threads);
  const auto folder = prepare_output_dir(options_);
  attach();
  start_books();
  start_pending();
  log::Progress progress(run_.end_time_s, "coupled");
  const double t_first = static_cast<double>(first_window_) * run_.window_s;
  progress.continues_from(t_first);
  // Ctrl-C / SIGTERM (the runner passes Ctrl-C to the controller only): end after this window with
  // its outputs and GOODBYE, which ends the fluid cleanly. A fluid stopped by a signal of its own
  // aborts at the next WINDOW instead; that ends this side with the fluid named.
  install_stop_handlers();
  clock_.restart();
  const long windows = run_.windows();
  long done = windows;
  bool stopped = false;
  try {
    for (long w = first_window_; w < windows && !stopped; ++w) {
      stopped = run_window(w);
      progress.update(window_span(w).end(), w + 1 - first_window_);
      if (stopped) done = w + 1;
    }
  } catch (const bridge::BridgeError&) {
    throw;  // the bridge told the fluid, or the fluid is the one that failed
  } catch (const std::exception& e) {
    controller_->abort(fmt::format("kiln-particles: {}", e.what()));  // the fluid stops at once, naming why
    throw;
  }
  clock_.lap(kOutput);
  controller_->finish();
  clock_.lap(kBridge);
  const double t_end = stopped ? window_span(done - 1).end() : run_.end_time_s;
  progress.finish(t_end, done - first_window_);
  if (const int status = finish(t_end - t_first); status != 0) return status;
  if (!stopped) {
    spdlog::info("results in {}", options_.output_dir.string());
    return 0;
  }
  spdlog::warn("stopped on request after {} windows at t = {:.6g} s; the outputs hold every row up to here", done,
               t_end);
  return stopped_exit_status;
}

CoupledRun::WindowSpan CoupledRun::window_span(long w) const {
  const double t = static_cast<double>(w) * run_.window_s;
  return {t, std::min(run_.window_s, run_.end_time_s - t)};
}

bool CoupledRun::run_window(long w) {
  const auto [t, dT] = window_span(w);
  const long n_steps = particles_.dem ? dem_steps_per_window(scene_, dT, dt_dem_) : 1;
  clock_.lap(kOutput);
  controller_->begin_window({static_cast<std::uint64_t>(w), t, dT, 0});
  if (parallel_) {
    pending_saved_ = saved(*pending_);
    controller_->send(std::move(pending_->outbox));
  }
  const bridge::Fields gas = receive_gas(w, t);  // outlives the window: wc_ views it
  if (parallel_ && w > 0) books_->add_sent(pending_->sent, pending_->exchanged);
  clock_.lap(kBridge);
  const auto gas_cells = coupling::gas_on_cells(gas);
  particles_.gather(x_, v_, d_);
  wc_->begin_window(gas_cells, x_, d_, n_steps);
  clock_.lap(kCoupling);
  advance_dem(t, n_steps, particles_.dem ? dt_dem_ : dT);
  controller_->progress(-1.0);  // the thermal core's progress is not measured (STATUS: -1, PROTOCOL.md 9)
  if (thermal_) advance_thermal(t, dT);
  books_->add_window(wc_->totals(), thermal_, contact_heat_gross_J_);
  send_sources(dT, gas_cells.gas_velocity());
  return close_window(w, t, dT);
}

bridge::Fields CoupledRun::receive_gas(long w, double t) {
  try {
    return controller_->receive();
  } catch (const bridge::BridgeError& e) {
    // A fluid stopped by its own signal aborts here, at t: both sides write their restart at t. A
    // fluid that aborted because its disk is full leaves no room for it: the fluid's cause goes on.
    if (e.code() == bridge::ErrorCode::peer_aborted) {
      try {
        save_restart(w, t);
      } catch (const OutputError& not_written) {
        spdlog::warn("no particles_restart.h5: {}", not_written.what());
      }
    }
    throw;
  }
}

// The sub-steps of the window: insertion, drag at the current positions and velocities, a DEM step
// with it, outlets. Without DEM one sub-step of dT accumulates the drag sums of fixed particles.
void CoupledRun::advance_dem(double t, long n_steps, double dt) {
  for (long k = 0; k < n_steps; ++k) {
    particles_.insert(t + static_cast<double>(k) * dt, dt,
                      [this](std::size_t first, std::size_t count) { particles_added(first, count); });
    if (check_step_) (*check_step_)();
    particles_.gather(x_, v_, d_);
    force_.resize(x_.size());
    clock_.lap(kDem);
    wc_->substep(x_, v_, d_, dt, force_);
    clock_.lap(kCoupling);
    if (!particles_.dem) continue;
    if (k == 0) check_drag_step(particles_, *wc_, dt);
    auto& sys = *particles_.dem->system;
    const auto count = static_cast<std::ptrdiff_t>(x_.size());
#pragma omp parallel for schedule(static) if (count > coupling::parallel_min_particles)
    for (std::ptrdiff_t p = 0; p < count; ++p) sys.set_external_force(static_cast<std::size_t>(p), force_[static_cast<std::size_t>(p)]);
    particles_.dem->freeze_if_due();
    sys.step();
    outlets::remove_departed(sys, particles_.dem->outlets, view_, [this](std::size_t i) { remove_particle(i); });
    // every step: a side that reports progress must keep it moving (progress_timeout_s, PROTOCOL.md 9)
    controller_->progress(static_cast<double>(k + 1) / static_cast<double>(n_steps));
    clock_.lap(kDem);
  }
}

// The thermal core over the window, in the gas around each particle and with the DEM's contact heat.
void CoupledRun::advance_thermal(double t, double dT) {
  std::vector<double> contact_heat;
  if (particles_.dem && particles_.dem->system->has_contact_heat()) {
    contact_heat = particles_.dem->system->take_heat_W(dT);
    contact_heat_gross_J_ = particles_.dem->system->take_contact_heat_gross_J();
  }
  samples_.assign(thermal_->size(), GasSample{});
  if (gas_thermal_) wc_->gas_samples(samples_);
  if (particles_.has_static_heat()) {  // a fixed bed: its pairs at the window-start temperatures
    std::vector<double> gas_K;
    if (gas_thermal_)
      for (const auto& s : samples_) gas_K.push_back(s.temperature_K);
    contact_heat_gross_J_ = particles_.static_heat_W(gas_K, contact_heat) * dT;
  }
  clock_.lap(kCoupling);
  thermal_->advance(t, dT, gas_thermal_ ? std::span<const GasSample>(samples_) : std::span<const GasSample>{},
                    contact_heat);
  clock_.lap(kDrying);
  if (gas_thermal_) wc_->add_exchange(thermal_->exchange());
  particles_.sync_dem();
  for (double m : thermal_->exchange().vapour_released_kg) evaporated_ += m;
  shown_gas_ = mean_gas(samples_);
}

// Serial: the window's sources go out now. Parallel: they wait for the next WINDOW.
void CoupledRun::send_sources(double dT, std::span<const double> gas_velocity) {
  bridge::Outbox out = controller_->outbox();
  const auto sent = coupling::write_sources(*wc_, dT, gas_velocity, out);
  clock_.lap(kCoupling);
  if (parallel_) {
    pending_ = Pending{std::move(out), sent, wc_->totals()};
    pending_saved_.clear();
    return;
  }
  controller_->send(std::move(out));
  books_->add_sent(sent, wc_->totals());
  clock_.lap(kBridge);
}

// The end of window w: its ledger row, the outputs on the output grid, restart points, and a stop on
// request (Ctrl-C, SIGTERM or [run] stop_after_windows), which ends the run with its outputs here.
bool CoupledRun::close_window(long w, double t, double dT) {
  particles_.gather(x_, v_, d_);
  if (thermal_) books_->add_zone_vapour(x_, *thermal_);
  books_->write_ledger_row(t + dT, thermal_, wall_heat_out(particles_), outlet_totals(particles_));
  const bool stopping = stop_requested() || w + 1 == stop_after_;
  const bool regular = (w + 1) % run_.windows_per_output() == 0 || w + 1 == run_.windows();
  // A stop between output times writes a row of its own; the restart holds the books without it,
  // so that a continued run (which drops that row) writes the rows an uninterrupted run does.
  if (stopping && !regular) save_restart(w + 1, t + dT);
  if (regular || stopping) {
    outputs_->write(t + dT, particles_, shown_gas_, evaporated_, t + dT - last_output_);
    if (thermal_) books_->write_zones(t + dT, x_, *thermal_, t + dT - last_output_);
    evaporated_ = 0;
    last_output_ = t + dT;
  }
  const bool periodic = windows_per_restart_ > 0 && (w + 1) % windows_per_restart_ == 0;
  if ((stopping && regular) || (!stopping && periodic)) {
    save_restart(w + 1, t + dT);
    if (thermal_) thermal_->restart_integrators();  // so that a run continued from here integrates as this one
  }
  return stopping;
}

// Where the run stands at a window boundary, for particles_restart.h5 (see coupled_restart.hpp).
void CoupledRun::save_restart(long next_window, double t_at) {
  CoupledRestart r;
  r.at = {next_window, t_at};
  r.regular_output_s = last_output_;
  r.evaporated_kg = evaporated_;
  r.last_output_s = last_output_;
  if (particles_.dem) {
    r.dem = particles_.dem->system->state();
    r.dem_extras = dem::scene_extras(*particles_.dem);
  }
  r.fixed_xyz = particles_.fixed_xyz();
  if (thermal_) r.thermal = thermal_->saved();
  r.books = books_->saved();
  if (parallel_) r.pending = pending_saved_.empty() ? saved(*pending_) : pending_saved_;
  write_coupled_restart(options_.output_dir / "particles_restart.h5", r);
  spdlog::info("particles_restart.h5: window {} at t = {:.6g} s", next_window, t_at);
}

void CoupledRun::remove_particle(std::size_t i) {
  if (thermal_) {
    books_->thermal()->record_removal(*thermal_, i, particles_.dem->system->pending_heat_J(i));
    thermal_->swap_remove(i);
  }
  particles_.dem->system->swap_remove(i);
  wc_->swap_remove(i);
}

void CoupledRun::particles_added(std::size_t first, std::size_t count) {
  wc_->append(count);
  if (thermal_)
    for (std::size_t i = first; i < first + count; ++i) books_->thermal()->record_insertion(*thermal_, i);
}

// The timing and the books at the end; 3 when they do not close.
int CoupledRun::finish(double simulated_s) {
  spdlog::info("{}", clock_.summary(simulated_s));
  if (locator_->outside_count() > 0)
    spdlog::warn("{} particle positions lay outside the fluid's cells and were mapped onto the boundary cells",
                 locator_->outside_count());
  spdlog::info("books: {}", books_->closure_summary(thermal_, walls_gave(particles_)));
  if (const auto verdict = books_->verdict(thermal_, ledger_tolerance, walls_gave(particles_)); !verdict.empty()) {
    spdlog::error("{}", verdict);
    return 3;
  }
  return 0;
}

}  // namespace

int run_coupled(const SceneFile& scene, const RunOptions& options) {
  CoupledRun run(scene, options);
  if (!run.log_plan()) return 0;
  return run.execute();
}

}  // namespace kiln::particles
