// The coupled run of kiln-fluid. The controller (kiln-particles) opens the windows; per window
// [t, t + dT] this side, in both schemes alike (bridge/PROTOCOL.md section 7):
//   waits for WINDOW (or GOODBYE: the run is over), sends its gas fields at t,
//   receives the particle sources (serial: of this window; parallel: of the previous one),
//   advances the gas from t to t + dT with them, writes the window's balance row.
// The first window's solid fraction is also the gas volume fraction at t = 0 (the particles are
// there from the start). A stop request (Ctrl-C, SIGTERM) ends the run at the next window with
// ABORT (or with GOODBYE when the controller stops too); the output files are complete either way.
#include "coupling/coupled_run.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <spdlog/spdlog.h>
#include <string>
#include <utility>

#include "coupling/coupled_outputs.hpp"
#include "coupling/fluid_restart.hpp"
#include "kiln/bridge/fluid_peer.hpp"
#include "kiln/bridge/scene_settings.hpp"
#include "kiln/io/run_folder.hpp"
#include "kiln/log/phase_clock.hpp"
#include "kiln/log/progress.hpp"
#include "kiln/log/stop_request.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::fluid {

namespace {

std::string names(const std::vector<bridge::FieldSpec>& fields) {
  std::string out;
  for (const auto& f : fields) out += (out.empty() ? "" : ", ") + f.name;
  return out.empty() ? "none" : out;
}

std::string read_names(const std::vector<bridge::FieldRead>& reads) {
  std::vector<bridge::FieldSpec> f;
  for (const auto& r : reads) f.push_back(r.field);
  return names(f);
}

// The [run] keys of this side. The controller chooses the windows; the field snapshots follow the
// particles' output times ([run] output_interval_s, unless [fluid.output] interval_s says
// otherwise), so that the runner's run.xmf shows gas and particles of the same instant. Restart
// files are written at the windows the controller writes its own at ([run] restart_interval_s).
struct RunKeys {
  double end_time_s;         // for the progress line
  long windows_per_restart;  // 0: only when the run stops early
  double output_interval_s;
};

RunKeys read_run_keys(const Params& run) {
  run.read_elsewhere({"mode"});  // the executable picked this run with it
  RunKeys k{};
  k.end_time_s = run.number("end_time_s", quantity::duration_s);
  k.windows_per_restart =
      run.has("restart_interval_s") ? restart::windows_per_restart(run, run.number("window_s", quantity::duration_s)) : 0;
  run.read_elsewhere({"window_s", "stop_after_windows"});  // the controller's
  k.output_interval_s = run.number_or("output_interval_s", k.end_time_s / 10.0, quantity::duration_s);
  return k;
}

// [fluid.prescribed] is the standalone run's: refused before the solver reads [fluid].
const SceneFile& without_prescribed_sources(const SceneFile& scene) {
  const auto fluid = scene.table("fluid");
  if (fluid.has("prescribed"))
    fluid.fail("prescribed", "[fluid.prescribed] sets the porosity and sources of standalone runs; in a coupled run "
                             "the particles send them (remove the table or set [run] mode to run standalone)");
  return scene;
}

// One coupled run of the fluid side. The constructor reads the scene (all of it before anything
// connects, so that --check needs no controller); execute() connects and runs the controller's
// windows, each as check, exchange (gas out, sources in), advance and close (balance row, outputs,
// restart point), and ends with the closing lines.
class CoupledFluidRun {
 public:
  CoupledFluidRun(const SceneFile& scene, const RunOptions& options);
  CoupledFluidRun(const CoupledFluidRun&) = delete;  // the solver's step observer holds `this`
  CoupledFluidRun& operator=(const CoupledFluidRun&) = delete;
  /// Logs the cells, the field offer and the endpoint; returns false for --check (nothing to run).
  [[nodiscard]] bool log_plan() const;
  /// The exit status: 0, or stopped_exit_status after a stop request.
  int execute();

 private:
  [[nodiscard]] bool continuing() const { return !options_.continue_from.empty(); }
  void restore();
  void connect();
  void start_windows();
  bool run_window(const bridge::Window& w);  // false: stopped on request
  void stop();
  void check_window(const bridge::Window& w) const;
  [[nodiscard]] bridge::Fields exchange();
  AdvanceReport advance(const bridge::Window& w, const bridge::Fields& sources);
  void close_window(const bridge::Window& w, const AdvanceReport& rep);
  void save_restart();
  int finish();

  // Wall time by phase (logged at the end as "timing: ..."): bridge = waiting for the controller's
  // WINDOW and sources and sending the gas; fluid = applying the sources and advancing the gas.
  enum Phase : std::size_t { kFluid, kBridge, kOutput };

  const RunOptions& options_;
  RunKeys run_;
  FluidSolver solver_;
  OutputSettings output_;
  bridge::CouplingScene coupling_;
  bridge::FieldOffer offer_;

  std::optional<RunFolder> folder_;
  restart::WindowPoint start_;
  coupling::ReceivedSources received_;
  std::vector<double> restored_outputs_;
  std::optional<bridge::FluidPeer> peer_;
  std::optional<coupling::CoupledOutputs> outputs_;
  double window_t_ = 0.0, window_dT_ = 1.0;
  std::optional<log::Progress> progress_;
  long windows_ = 0, steps_ = 0;
  bool stopped_ = false;
  log::PhaseClock clock_{{"fluid", "bridge", "output"}};
};

CoupledFluidRun::CoupledFluidRun(const SceneFile& scene, const RunOptions& options)
    : options_(options),
      run_(read_run_keys(scene.table("run"))),
      solver_(without_prescribed_sources(scene)),
      output_(read_output_settings(scene.table("fluid"), run_.output_interval_s, solver_.grid())),
      coupling_(bridge::CouplingScene::from_scene(scene, options.output_dir)) {  // reads [coupling] fluid too
  scene.check_unread(SceneTables::particles_only());
  offer_ = coupling::fluid_offer(solver_.settings());
}

bool CoupledFluidRun::log_plan() const {
  spdlog::info("coupled: {} cells, offers writes [{}], reads [{}] (solid_volume_fraction required); endpoint {}, {} scheme",
               solver_.cells().cell_count(), names(offer_.writes), read_names(offer_.reads), coupling_.endpoint,
               coupling_.scheme == bridge::Scheme::parallel ? "parallel" : "serial");
  if (!options_.check_only) return true;
  spdlog::info("scene {} is valid for a coupled run (not connecting)", options_.scene_file.string());
  return false;
}

int CoupledFluidRun::execute() {
  folder_.emplace(options_.output_dir, "fluid", "kiln-fluid");  // before anything is written there
  if (continuing()) restore();
  connect();
  start_windows();
  try {
    while (const auto w = peer_->next_window())
      if (!run_window(*w)) break;
    clock_.lap(kBridge);
  } catch (const bridge::BridgeError&) {
    throw;  // the controller failed or left: it knows (or the bridge told it); nothing to add
  } catch (const std::exception& e) {
    peer_->abort(fmt::format("kiln-fluid: {}", e.what()));
    throw;
  }
  return finish();
}

void CoupledFluidRun::restore() {
  auto saved = coupling::read_fluid_restart(options_.continue_from, solver_);
  start_ = saved.at;
  received_ = saved.received;
  restored_outputs_ = std::move(saved.outputs);
  if (std::abs(solver_.time() - start_.time_s) > 1e-12 * std::max(1.0, start_.time_s))
    throw FluidError(fmt::format("{}: the solver state is at t = {:.9g} s, the file at {:.9g} s",
                                 options_.continue_from.string(), solver_.time(), start_.time_s));
  spdlog::info("continuing from {}: window {} at t = {:.6g} s", options_.continue_from.string(), start_.window,
               start_.time_s);
}

void CoupledFluidRun::connect() {
  peer_.emplace(coupling_.fluid("kiln-fluid", KILN_VERSION));
  peer_->connect(offer_, coupling::announced_cells(solver_.cells()));
  // The output files only once the controller has taken this fluid: a run refused before (a scene the
  // particle side rejects, a handshake that fails) leaves no fields.h5 or balance.csv that look like one.
  outputs_.emplace(options_, solver_, output_, continuing());
  if (!restored_outputs_.empty()) outputs_->continue_at(restored_outputs_);
  const auto& schema = peer_->schema();
  spdlog::info("attached to {}; particles -> fluid [{}], fluid -> particles [{}]", peer_->peer().describe(),
               names(schema.controller_writes), names(schema.fluid_writes));
  // No particle sends vapour (a heat-only scene): the vapour equation has nothing to carry.
  if (!continuing() && solver_.solves_vapour() && !solver_.settings().vapour_given &&
      std::ranges::none_of(schema.controller_writes, [](const auto& f) { return f.name == bridge::name_of(bridge::FieldId::vapour_source); }))
    solver_.stop_vapour_transport();
}

void CoupledFluidRun::start_windows() {
  solver_.on_step([this](const StepRecord&) {
    peer_->check();  // a lost or aborting controller ends a long window at once, not at its end
    peer_->progress((solver_.time() - window_t_) / window_dT_);
  });
  progress_.emplace(run_.end_time_s, "fluid");
  progress_->continues_from(solver_.time());
  windows_ = start_.window;
  clock_.restart();
}

bool CoupledFluidRun::run_window(const bridge::Window& w) {
  clock_.lap(kBridge);
  if (stop_requested()) {
    stop();
    return false;
  }
  check_window(w);
  const bridge::Fields sources = exchange();
  const AdvanceReport rep = advance(w, sources);
  close_window(w, rep);
  return true;
}

void CoupledFluidRun::stop() {
  stopped_ = true;
  save_restart();
  peer_->abort(fmt::format("kiln-fluid was stopped (Ctrl-C or SIGTERM) after {} windows at t = {:.6g} s", windows_,
                           solver_.time()));
}

void CoupledFluidRun::check_window(const bridge::Window& w) const {
  if (continuing() && std::cmp_not_equal(w.index, windows_))
    throw FluidError(fmt::format("the controller opened window {}, but this fluid continues from window {} of {} "
                                 "(the two restart files are of different windows)",
                                 w.index, windows_, options_.continue_from.string()));
  if (std::abs(w.t - solver_.time()) > 1e-9 * std::max(1.0, std::abs(w.t)))
    throw FluidError(fmt::format("the controller opened window {} at t = {:.9g} s, but the fluid is at t = {:.9g} s "
                                 "(a coupled fluid starts at 0 and follows the windows without gaps)",
                                 w.index, w.t, solver_.time()));
}

// The gas at the window's start out, the particle sources in.
bridge::Fields CoupledFluidRun::exchange() {
  bridge::Outbox gas = peer_->outbox(bridge::Outbox::Init::none);
  coupling::write_gas_fields(solver_, gas);
  clock_.lap(kFluid);
  peer_->send(std::move(gas));
  const bridge::Fields sources = peer_->receive();
  clock_.lap(kBridge);
  return sources;
}

// The sources applied and booked, the gas advanced over the window.
AdvanceReport CoupledFluidRun::advance(const bridge::Window& w, const bridge::Fields& sources) {
  const auto got = coupling::apply_sources(solver_, sources, w.dT, windows_ == 0);
  if (windows_ == 0) outputs_->initial(solver_, received_);
  received_.all += got.all;
  received_.solid_cells += got.solid_cells;
  window_t_ = w.t;
  window_dT_ = w.dT;
  if (windows_ == 0) clock_.lap(kOutput);
  const AdvanceReport rep = solver_.advance(w.t, w.dT);
  peer_->progress(-1.0);  // the outputs that follow are not measured: STATUS progress must move or say -1
  clock_.lap(kFluid);
  ++windows_;
  steps_ += rep.steps;
  return rep;
}

// The window's balance row, probes and snapshot, and a restart point when one is due.
void CoupledFluidRun::close_window(const bridge::Window& w, const AdvanceReport& rep) {
  outputs_->window(windows_, w.dT, rep, solver_, received_);
  if (run_.windows_per_restart > 0 && windows_ % run_.windows_per_restart == 0) save_restart();
  progress_->update(solver_.time(), windows_ - start_.window);
  clock_.lap(kOutput);
}

void CoupledFluidRun::save_restart() {
  coupling::write_fluid_restart(options_.output_dir / "fluid_restart.h5", solver_,
                                {{windows_, solver_.time()}, received_, outputs_->saved()});
}

int CoupledFluidRun::finish() {
  // The controller said GOODBYE before the end (it was stopped): this side stands where it does.
  if (!stopped_ && solver_.time() < run_.end_time_s * (1.0 - 1e-12)) save_restart();
  outputs_->finish(solver_);
  progress_->finish(solver_.time(), windows_ - start_.window);
  solver_.report_capped_solves();
  clock_.lap(kOutput);
  spdlog::info("{}", clock_.summary(solver_.time() - start_.time_s));  // the time this run advanced
  const double worst = coupling::CoupledBalance::worst_relative_imbalance(solver_, received_);
  spdlog::info("{} {} windows to t = {:.6g} s, {} fluid steps; gas books close to {:.2e} relative; heat {:.6g} J, "
               "vapour {:.6g} kg received; results in {}",
               stopped_ ? "stopped after" : "done:", windows_, solver_.time(), steps_, worst,
               received_.all.heat_J + received_.all.vapour_enthalpy_J, received_.all.vapour_kg,
               options_.output_dir.string());
  const auto& lost = received_.solid_cells;
  if (lost.heat_J != 0.0 || lost.vapour_kg != 0.0 || lost.vapour_enthalpy_J != 0.0)
    spdlog::warn("sources sent into solid cells were not applied: heat {:.6g} J, vapour {:.6g} kg, vapour enthalpy "
                 "{:.6g} J (balance.csv *_in_solid_cells)",
                 lost.heat_J, lost.vapour_kg, lost.vapour_enthalpy_J);
  return stopped_ || stop_requested() ? stopped_exit_status : 0;
}

}  // namespace

int run_coupled(const SceneFile& scene, const RunOptions& options) {
  CoupledFluidRun run(scene, options);
  return run.log_plan() ? run.execute() : 0;
}

}  // namespace kiln::fluid
