// The dem run mode: DEM motion without a fluid (packing, settling, drums, hoppers, outlets), with
// contact and wall heat integrated by ThermalCore when the scene has [contact_heat].
//
// Each coupling window ([run] window_s) runs whole DEM steps ([dem] time_step_s); the window-average
// contact heat per particle goes to ThermalCore::advance (no gas: no convection, no drying), and the
// new masses, diameters and temperatures come back to the DEM.
#include <array>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <memory>
#include <optional>

#include "runs/dem_scene.hpp"
#include "runs/restart.hpp"
#include "dem/snapshot_writer.hpp"
#include "kiln/io/csv_writer.hpp"
#include "kiln/io/text_file.hpp"
#include "kiln/log/progress.hpp"
#include "kiln/log/stop_request.hpp"
#include "runs/dem_step_check.hpp"
#include "runs/particle_batch.hpp"
#include "runs/run_modes.hpp"
#include "runs/run_output.hpp"
#include "runs/run_settings.hpp"
#include "runs/thermal_ledger.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

namespace {

using dem::DemScene;

constexpr double ledger_tolerance = 1e-8;  // relative, as the coupled runs' books

// ThermalCore in step with the DEM's particle order (built only with [contact_heat]), and its books:
// the particles' energy (their enthalpy changes by the contact and wall heat) and the wall heat (what
// they received through contacts is what the walls gave: pair contacts cancel).
struct DemThermal {
  std::optional<ThermalCore> core;
  std::optional<ThermalLedger> ledger;  // from the particles present at the start on
  std::unique_ptr<CsvWriter> ledger_csv;

  void append(DemScene& d, const std::vector<std::size_t>& added, const insertion::Inserter& from) {
    if (!core) return;
    auto& sys = *d.system;
    for (std::size_t k = 0; k < added.size(); ++k) {
      const std::size_t i = added[k];
      append_inserted(*core, {2 * sys.radius(i), sys.temperature(i), from.moisture_dry_basis(k)}, from.start().moisture_where);
      sys.set_mass_radius(i, core->mass_kg(i), 0.5 * core->diameter_m()[i]);
      if (ledger) ledger->record_insertion(*core, i);
    }
  }
  void start_books(const std::filesystem::path& dir) {
    if (!core) return;
    ledger.emplace(*core);
    ledger_csv = std::make_unique<CsvWriter>(
        dir / "ledger.csv",
        std::vector<std::string>{"time_s", "particles", "particle_enthalpy_change_J", "external_heat_J",
                                 "wall_heat_out_J", "energy_residual_J", "wall_heat_residual_J"},
        17);
  }
  void end_window(DemScene& d, double t, double window_s) {
    auto& sys = *d.system;
    if (!core) return;
    const auto heat = sys.take_heat_W(window_s);
    core->advance(t, window_s, {}, heat);
    ledger->add_window(*core, sys.take_contact_heat_gross_J());
    const auto temperature = core->temperature_K();
    for (std::size_t i = 0; i < sys.size(); ++i) {
      sys.set_temperature(i, temperature[i]);
      sys.set_mass_radius(i, core->mass_kg(i), 0.5 * core->diameter_m()[i]);
    }
  }
  // A restart point: the thermal core's state and the books go into the restart file's numbers
  // ("thermal:<array>", "ledger"); the integrators start afresh here, as they will in the continued run.
  void save(dem::RestartExtras& extras) {
    if (!core) return;
    core->restart_integrators();
    for (const auto& [name, values] : core->saved()) extras.numbers["thermal:" + name] = values;
    extras.numbers["ledger"] = ledger->saved();
  }
  // The thermal core of a continued run, as the restart point left it; returns the books' totals
  // (restored once start_books has built the ledger).
  std::vector<double> restore(const SceneFile& scene, const DemScene& d, const dem::RestartExtras& extras) {
    const auto books = extras.numbers.find("ledger");
    if (books == extras.numbers.end())
      scene.table("dem").fail("restart_from", fmt::format("{} was written by a run without [contact_heat]: it holds no "
                                                          "particle temperatures or books to continue",
                                                          d.restart_from));
    restart::Arrays saved;
    for (const auto& [name, values] : extras.numbers)
      if (name.starts_with("thermal:")) saved[name.substr(8)] = values;
    core->restore(saved);
    if (core->size() != d.system->size())
      scene.table("dem").fail("restart_from", fmt::format("{}: {} particles in the DEM state, {} in the thermal state",
                                                          d.restart_from, d.system->size(), core->size()));
    return books->second;
  }
  // Before particle i leaves: its enthalpy and the contact heat of this window so far leave with it.
  void record_removal(const DemScene& d, std::size_t i) {
    if (core) ledger->record_removal(*core, i, d.system->pending_heat_J(i));
  }
  [[nodiscard]] LedgerClosure close(const DemScene& d) const {
    double walls = 0;
    for (double w : d.system->wall_heat_out_J()) walls += w;
    return ledger->close(*core, walls);
  }
  void write_books(const DemScene& d) {
    if (!core) return;
    const auto c = close(d);
    const Book& walls = c.books.back();
    const std::array<double, 7> row{d.system->time(), static_cast<double>(core->size()), c.energy_change_J,
                                    ledger->external_heat_J(), walls.terms[0].value,
                                    c.energy_change_J - c.energy_exchanged_J, walls.residual()};
    ledger_csv->write_row(row);
  }
  // 0, or 3 with the leaking books named.
  [[nodiscard]] int verdict(const DemScene& d) const {
    if (!core) return 0;
    const auto c = close(d);
    spdlog::info("books: particle energy closes to {:.2e}, wall heat to {:.2e}", c.energy_relative_residual(),
                 c.books.back().relative_residual());
    if (const auto leak = c.verdict(ledger_tolerance); !leak.empty()) {
      spdlog::error("{}", leak);
      return 3;
    }
    return 0;
  }
};

std::string bridge_columns(const dem::DemSystem& sys) {
  if (!sys.has_cohesion()) return "";
  const auto& b = sys.bridge_stats();
  const auto n = b.pair_bridges + b.wall_bridges;
  return fmt::format(",{},{},{:.6e}", b.pair_bridges, b.wall_bridges,
                     n > 0 ? b.capillary_force_sum_N / static_cast<double>(n) : 0.0);
}

void insert(DemScene& d, DemThermal& thermal, double t, double dt) {
  for (auto& ins : d.inserters) {
    const auto added = ins->insert(*d.system, t, dt);
    thermal.append(d, added, *ins);
  }
}

}  // namespace

int run_dem(const SceneFile& scene, const RunOptions& options) {
  const auto run = RunSettings::from_scene(scene);
  DemScene d = dem::build_dem_scene(scene);
  DemThermal thermal;
  if (scene.has("contact_heat")) thermal.core.emplace(scene);
  scene.check_unread(SceneTables::fluid_only());
  auto& sys = *d.system;
  if (options.threads > 0) sys.set_threads(options.threads);
  if (sys.arrays().liquid)
    scene.table("cohesion").fail("liquid", "\"surface_water\" bridges need a run that dries the particles (a "
                                           "coupled run); the dem mode has no gas: use liquid = \"fixed\"");
  const double dt = sys.settings().time_step_s;
  const long steps_per_window = dem_steps_per_window(scene, run.window_s, dt);

  std::optional<std::vector<double>> ledger_totals;  // the books of a continued run with contact heat
  if (!d.restart_from.empty()) {
    dem::RestartExtras extras;
    sys.restore(dem::read_restart(d.restart_from, extras));
    dem::apply_scene_extras(d, extras);
    if (thermal.core) ledger_totals = thermal.restore(scene, d, extras);
    spdlog::info("restarted from {} at t = {:.6g} s ({} particles)", d.restart_from, sys.time(), sys.size());
  } else {
    insert(d, thermal, 0.0, 0.0);
  }
  DemStepCheck check_step(scene, sys);
  check_step();
  if (options.check_only) {
    spdlog::info("scene is valid: {}", options.scene_file.string());
    return 0;
  }
  const auto folder = prepare_output_dir(options);
  thermal.start_books(options.output_dir);
  if (ledger_totals) thermal.ledger->restore(*ledger_totals);
  dem::SnapshotWriter snapshots(options.output_dir);
  TextFile summary(options.output_dir / "dem_summary.csv", false);
  // With [cohesion] three more columns: the bridges of the last step and their mean capillary force.
  summary.append(std::string("time_s,particles,kinetic_energy_J,contacts,inserted_kg,left_kg,rebuilds") +
                 (sys.has_cohesion() ? ",pair_bridges,wall_bridges,mean_capillary_force_N\n" : "\n"));
  auto write_outputs = [&] {
    std::vector<dem::SnapshotField> extra;
    if (thermal.core && thermal.core->has_drying()) {
      extra.push_back({"moisture_kg", std::vector<double>(thermal.core->moisture_kg().begin(), thermal.core->moisture_kg().end())});
    }
    snapshots.write(sys, extra);
    double inserted = 0, left = 0;
    for (const auto& ins : d.inserters) inserted += ins->inserted_mass_kg();
    for (const auto& o : d.outlets) left += o.mass_kg;
    summary.append(fmt::format("{:.9g},{},{:.6e},{},{:.9g},{:.9g},{}{}\n", sys.time(), sys.size(), sys.kinetic_energy_J(),
                               sys.contacts(), inserted, left, sys.rebuilds(), bridge_columns(sys)));
    thermal.write_books(d);
  };
  outlets::ThermalView view;
  if (thermal.core) {
    view.temperature_K = [&](std::size_t i) { return thermal.core->temperature_K()[i]; };
    view.enthalpy_J = [&](std::size_t i) { return thermal.core->enthalpy_J(i); };
    if (thermal.core->has_drying()) view.water_kg = [&](std::size_t i) { return thermal.core->moisture_kg()[i]; };
  }
  auto remove = [&](std::size_t i) {
    thermal.record_removal(d, i);
    sys.swap_remove(i);
    if (thermal.core) thermal.core->swap_remove(i);
  };

  const long windows_per_output = run.windows_per_output();
  const long windows_per_restart =
      d.restart_interval_s > 0 ? std::max(1L, std::lround(d.restart_interval_s / run.window_s)) : 0;
  auto save_restart = [&] {
    auto extras = dem::scene_extras(d);
    thermal.save(extras);
    dem::write_restart(options.output_dir / "restart.h5", sys.state(), extras);
    sys.request_rebuild();  // so that a run restarted here continues identically
  };
  const long first = std::lround(sys.time() / run.window_s);
  if (first == 0) write_outputs();
  log::Progress progress(run.end_time_s, "dem");
  progress.continues_from(sys.time());
  install_stop_handlers();
  for (long w = first; w < run.windows(); ++w) {
    const double t_window = w * run.window_s;
    for (long k = 0; k < steps_per_window; ++k) {
      insert(d, thermal, sys.time(), dt);
      check_step();
      d.freeze_if_due();
      sys.step();
      outlets::remove_departed(sys, d.outlets, view, remove);
    }
    thermal.end_window(d, t_window, run.window_s);
    // Ctrl-C / SIGTERM: finish this window, then leave complete outputs and a restart file behind.
    const bool stopping = stop_requested();
    if ((w + 1) % windows_per_output == 0 || w + 1 == run.windows() || stopping) write_outputs();
    if ((windows_per_restart > 0 && (w + 1) % windows_per_restart == 0) || stopping) save_restart();
    progress.update(sys.time(), w + 1 - first);
    if (stopping) {
      spdlog::warn("stopped on request at t = {:.6g} s; the snapshots and dem_summary.csv hold every output up to "
                   "here, and restart.h5 continues the run ([dem] restart_from)", sys.time());
      return stopped_exit_status;
    }
  }
  progress.finish(sys.time(), run.windows() - first);
  for (const auto& o : d.outlets)
    spdlog::info("{}: {} particles, {:.6g} kg left (water {:.6g} kg, mean temperature {:.5g} K)", o.label, o.count,
                 o.mass_kg, o.water_kg, o.mass_kg > 0 ? o.temperature_mass_sum / o.mass_kg : 0.0);
  spdlog::info("dem: {} particles at t = {:.6g} s after {} steps ({} neighbour rebuilds)", sys.size(), sys.time(),
               sys.steps(), sys.rebuilds());
  return thermal.verdict(d);
}

}  // namespace kiln::particles
