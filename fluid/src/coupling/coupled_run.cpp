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
#include <memory>
#include <spdlog/spdlog.h>
#include <string>
#include <utility>

#include "coupling/coupled_balance.hpp"
#include "coupling/exchange.hpp"
#include "kiln/bridge/fluid_peer.hpp"
#include "kiln/bridge/scene_settings.hpp"
#include "kiln/log/phase_clock.hpp"
#include "kiln/log/progress.hpp"
#include "kiln/io/run_folder.hpp"
#include "kiln/log/stop_request.hpp"
#include "output/field_writer.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::fluid {

namespace {

constexpr std::string_view fluid_restart_format = "kiln coupled fluid restart 1";

std::vector<double> values(const coupling::SourceTotals& s) {
  return {s.volume_time_m3s, s.heat_J, s.vapour_kg, s.vapour_enthalpy_J};
}
coupling::SourceTotals totals(const std::vector<double>& v) { return {v[0], v[1], v[2], v[3]}; }

coupling::ReceivedSources received_from(const restart::Arrays& books) {
  return {totals(restart::take(books, "received", 4)), totals(restart::take(books, "received_in_solid_cells", 4))};
}

// DIR/fluid_restart.h5: the solver's state, the received totals behind balance.csv and the snapshot
// bookkeeping at a window boundary (the controller writes particles_restart.h5 at the same one).
void write_fluid_restart(const std::filesystem::path& file, const restart::WindowPoint& at, const FluidSolver& solver,
                         const coupling::ReceivedSources& received, const std::vector<double>& outputs) {
  restart::write_file(file, fluid_restart_format, at, [&](const h5::Group& root) {
    root.set_attribute("regular_output_s", outputs.at(1));
    restart::write_arrays(root.create_group("solver"), solver.restart_state());
    restart::write_arrays(root.create_group("books"), {{"received", values(received.all)},
                                                       {"received_in_solid_cells", values(received.solid_cells)},
                                                       {"outputs", outputs}});
  });
  spdlog::info("fluid_restart.h5: window {} at t = {:.6g} s", at.window, at.time_s);
}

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

// Field snapshots at the output interval, probes and balance rows every window.
class CoupledOutputs {
 public:
  /// `append`: a continued run adds to the files of the run it continues (then continue_at()).
  CoupledOutputs(const RunOptions& o, const FluidSolver& solver, const OutputSettings& s, bool append)
      : fields_(o.output_dir, solver.cells(), append), balance_(o.output_dir / "balance.csv", append),
        interval_(s.interval_s), next_(s.interval_s) {
    if (!s.probes.empty())
      probes_ = std::make_unique<ProbeWriter>(o.output_dir / "probes.csv", s.probes, solver, append);
  }
  /// The snapshot bookkeeping, for restart files: next snapshot time and last snapshot time.
  [[nodiscard]] std::vector<double> saved() const { return {next_, last_}; }
  void continue_at(const std::vector<double>& saved) {
    next_ = saved.at(0);
    last_ = saved.at(1);
  }
  void initial(const FluidSolver& solver, const coupling::ReceivedSources& none) {
    balance_.write(0, 0.0, {}, solver, none);
    snapshot(solver);
    if (probes_) probes_->write(solver);
  }
  void window(long windows, double dT, const AdvanceReport& rep, const FluidSolver& solver,
              const coupling::ReceivedSources& received) {
    balance_.write(windows, dT, rep, solver, received);
    if (probes_) probes_->write(solver);
    if (solver.time() >= next_ * (1.0 - 1e-12)) {
      snapshot(solver);
      while (next_ <= solver.time() * (1.0 + 1e-12)) next_ += interval_;
    }
  }
  /// The last state, unless it was just written.
  void finish(const FluidSolver& solver) {
    if (fields_.snapshots() > 0 && last_ < solver.time()) snapshot(solver);
  }

 private:
  void snapshot(const FluidSolver& solver) {
    fields_.write(solver);
    last_ = solver.time();
  }
  FieldWriter fields_;
  coupling::CoupledBalance balance_;
  std::unique_ptr<ProbeWriter> probes_;
  double interval_, next_, last_ = -1.0;
};

}  // namespace

int run_coupled(const SceneFile& scene, const RunOptions& options) {
  const auto run = scene.table("run");
  (void)run.has("mode");  // read by the executable to pick the run mode
  const double end_time = run.number("end_time_s", quantity::duration_s);  // for the progress line
  // The controller chooses the windows; the field snapshots follow the particles' output times
  // ([run] output_interval_s, unless [fluid.output] interval_s says otherwise), so that the runner's
  // run.xmf shows gas and particles of the same instant. Restart files are written at the windows
  // the controller writes its own at ([run] restart_interval_s); stop_after_windows is the controller's.
  const long windows_per_restart =
      run.has("restart_interval_s") ? restart::windows_per_restart(run, run.number("window_s", quantity::duration_s)) : 0;
  (void)run.has("window_s");
  (void)run.has("stop_after_windows");
  const double output_interval = run.number_or("output_interval_s", end_time / 10.0, quantity::duration_s);
  const auto fluid = scene.table("fluid");
  if (fluid.has("prescribed"))
    fluid.fail("prescribed", "[fluid.prescribed] sets the porosity and sources of standalone runs; in a coupled run "
                             "the particles send them (remove the table or set [run] mode to run standalone)");
  FluidSolver solver(scene);
  const auto output = read_output_settings(fluid, output_interval, solver.grid());
  const auto coupling = bridge::CouplingScene::from_scene(scene, options.output_dir);
  if (const auto c = scene.optional_table("coupling")) (void)c->has("fluid");  // the runner's: which fluid code
  scene.check_unread(SceneTables::particles_only());
  const auto offer = coupling::fluid_offer(solver.settings());
  spdlog::info("coupled: {} cells, offers writes [{}], reads [{}] (solid_volume_fraction required); endpoint {}, {} scheme",
               solver.cells().cell_count(), names(offer.writes), read_names(offer.reads), coupling.endpoint,
               coupling.scheme == bridge::Scheme::parallel ? "parallel" : "serial");
  if (options.check_only) {
    spdlog::info("scene {} is valid for a coupled run (not connecting)", options.scene_file.string());
    return 0;
  }

  const RunFolder folder(options.output_dir, "fluid", "kiln-fluid");  // before anything is written there
  restart::WindowPoint start;
  coupling::ReceivedSources received;
  std::vector<double> restored_outputs;
  if (!options.continue_from.empty()) {
    const auto f = restart::open_file(options.continue_from, fluid_restart_format, start);
    solver.restore(restart::read_arrays(f.root().open_group("solver")));
    const auto books = restart::read_arrays(f.root().open_group("books"));
    received = received_from(books);
    restored_outputs = restart::take(books, "outputs", 2);
    if (std::abs(solver.time() - start.time_s) > 1e-12 * std::max(1.0, start.time_s))
      throw FluidError(fmt::format("{}: the solver state is at t = {:.9g} s, the file at {:.9g} s",
                                   options.continue_from.string(), solver.time(), start.time_s));
    spdlog::info("continuing from {}: window {} at t = {:.6g} s", options.continue_from.string(), start.window,
                 start.time_s);
  }
  bridge::FluidPeer peer(coupling.fluid("kiln-fluid", KILN_VERSION));
  peer.connect(offer, coupling::announced_cells(solver.cells()));
  // The output files only once the controller has taken this fluid: a run refused before (a scene the
  // particle side rejects, a handshake that fails) leaves no fields.h5 or balance.csv that look like one.
  CoupledOutputs outputs(options, solver, output, !options.continue_from.empty());
  if (!restored_outputs.empty()) outputs.continue_at(restored_outputs);
  const auto& schema = peer.schema();
  spdlog::info("attached to {}; particles -> fluid [{}], fluid -> particles [{}]", peer.peer().describe(),
               names(schema.controller_writes), names(schema.fluid_writes));
  // No particle sends vapour (a heat-only scene): the vapour equation has nothing to carry.
  if (options.continue_from.empty() && solver.solves_vapour() && !solver.settings().vapour_given &&
      std::ranges::none_of(schema.controller_writes, [](const auto& f) { return f.name == bridge::name_of(bridge::FieldId::vapour_source); }))
    solver.stop_vapour_transport();

  double window_t = 0.0, window_dT = 1.0;
  solver.on_step([&](const StepRecord&) {
    peer.check();  // a lost or aborting controller ends a long window at once, not at its end
    peer.progress((solver.time() - window_t) / window_dT);
  });
  log::Progress progress(end_time, "fluid");
  progress.continues_from(solver.time());
  long windows = start.window, steps = 0;
  auto save_restart = [&] {
    write_fluid_restart(options.output_dir / "fluid_restart.h5", {windows, solver.time()}, solver, received,
                        outputs.saved());
  };
  bool stopped = false;
  // Wall time by phase (logged at the end as "timing: ..."): bridge = waiting for the controller's
  // WINDOW and sources and sending the gas; fluid = applying the sources and advancing the gas.
  enum Phase : std::size_t { kFluid, kBridge, kOutput };
  log::PhaseClock clock({"fluid", "bridge", "output"});
  try {
    while (const auto w = peer.next_window()) {
      clock.lap(kBridge);
      if (stop_requested()) {
        stopped = true;
        save_restart();
        peer.abort(fmt::format("kiln-fluid was stopped (Ctrl-C or SIGTERM) after {} windows at t = {:.6g} s", windows,
                               solver.time()));
        break;
      }
      if (!options.continue_from.empty() && std::cmp_not_equal(w->index, windows))
        throw FluidError(fmt::format("the controller opened window {}, but this fluid continues from window {} of {} "
                                     "(the two restart files are of different windows)",
                                     w->index, windows, options.continue_from.string()));
      if (std::abs(w->t - solver.time()) > 1e-9 * std::max(1.0, std::abs(w->t)))
        throw FluidError(fmt::format("the controller opened window {} at t = {:.9g} s, but the fluid is at t = {:.9g} s "
                                     "(a coupled fluid starts at 0 and follows the windows without gaps)",
                                     w->index, w->t, solver.time()));
      bridge::Outbox gas = peer.outbox(bridge::Outbox::Init::none);
      coupling::write_gas_fields(solver, gas);
      clock.lap(kFluid);
      peer.send(std::move(gas));
      const bridge::Fields sources = peer.receive();
      clock.lap(kBridge);
      const auto got = coupling::apply_sources(solver, sources, w->dT, windows == 0);
      if (windows == 0) outputs.initial(solver, received);
      received.all += got.all;
      received.solid_cells += got.solid_cells;
      window_t = w->t;
      window_dT = w->dT;
      if (windows == 0) clock.lap(kOutput);
      const AdvanceReport rep = solver.advance(w->t, w->dT);
      peer.progress(-1.0);  // the outputs that follow are not measured: STATUS progress must move or say -1
      clock.lap(kFluid);
      ++windows;
      steps += rep.steps;
      outputs.window(windows, w->dT, rep, solver, received);
      if (windows_per_restart > 0 && windows % windows_per_restart == 0) save_restart();
      progress.update(solver.time(), windows - start.window);
      clock.lap(kOutput);
    }
    clock.lap(kBridge);
  } catch (const bridge::BridgeError&) {
    throw;  // the controller failed or left: it knows (or the bridge told it); nothing to add
  } catch (const std::exception& e) {
    peer.abort(fmt::format("kiln-fluid: {}", e.what()));
    throw;
  }
  // The controller said GOODBYE before the end (it was stopped): this side stands where it does.
  if (!stopped && solver.time() < end_time * (1.0 - 1e-12)) save_restart();
  outputs.finish(solver);
  progress.finish(solver.time(), windows - start.window);
  solver.report_capped_solves();
  clock.lap(kOutput);
  spdlog::info("{}", clock.summary(solver.time() - start.time_s));  // the time this run advanced
  const double worst = coupling::CoupledBalance::worst_relative_imbalance(solver, received);
  spdlog::info("{} {} windows to t = {:.6g} s, {} fluid steps; gas books close to {:.2e} relative; heat {:.6g} J, "
               "vapour {:.6g} kg received; results in {}",
               stopped ? "stopped after" : "done:", windows, solver.time(), steps, worst,
               received.all.heat_J + received.all.vapour_enthalpy_J, received.all.vapour_kg,
               options.output_dir.string());
  const auto& lost = received.solid_cells;
  if (lost.heat_J != 0.0 || lost.vapour_kg != 0.0 || lost.vapour_enthalpy_J != 0.0)
    spdlog::warn("sources sent into solid cells were not applied: heat {:.6g} J, vapour {:.6g} kg, vapour enthalpy "
                 "{:.6g} J (balance.csv *_in_solid_cells)",
                 lost.heat_J, lost.vapour_kg, lost.vapour_enthalpy_J);
  return stopped || stop_requested() ? stopped_exit_status : 0;
}

}  // namespace kiln::fluid
