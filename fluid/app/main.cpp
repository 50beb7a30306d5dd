// kiln-fluid: the gas-phase process. [run] mode = "coupled": the fluid side of a two-way coupled
// run, attached to kiln-particles through the bridge. Otherwise standalone: prescribed porosity and
// sources from the scene (or an HDF5 file). Either way it writes fields (HDF5 + XDMF), probes and
// the balance ledger to the output folder.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "coupling/coupled_run.hpp"
#include "kiln/bridge/process_exit.hpp"
#include "kiln/cli/solver_command_line.hpp"
#include "kiln/log/logging.hpp"
#include "kiln/log/stop_request.hpp"
#include "kiln/scene/scene_file.hpp"
#include "output/run.hpp"
#include "solver/fluid_solver.hpp"
#include "solver/model_catalogue.hpp"

namespace {

int run(const kiln::fluid::RunOptions& options) {
  const auto scene = kiln::SceneFile::load(options.scene_file);
  scene.check_tables();
  const auto run_table = scene.table("run");
  const bool coupled = run_table.has("mode") && run_table.string("mode") == "coupled";
  return coupled ? kiln::fluid::run_coupled(scene, options) : kiln::fluid::run_prescribed(scene, options);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kiln-fluid: volume-averaged gas flow with energy and water vapour on a Cartesian grid.\n"
               "Logs go to stderr; results go to the output folder."};
  kiln::fluid::RunOptions options;
  std::string scene;
  std::string log_level = "info";
  int threads = 0;
  bool list_models = false;
  app.add_option("scene", scene, "scene file (TOML)")->check(CLI::ExistingFile);
  app.add_option("--out,-o", options.output_dir, "output folder (created if missing); in a coupled run also the "
                                                 "folder of the bridge socket")
      ->default_str("out");
  app.add_option("--threads,-t", threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--list-models", list_models, "print every selectable model with its reference and parameters");
  app.add_flag("--check", options.check_only, "validate the scene and build the solver, run nothing (no connection)");
  app.add_option("--continue-from", options.continue_from,
                 "coupled runs: continue from this fluid_restart.h5 (written when a run stops, or every [run] "
                 "restart_interval_s), appending to the outputs in --out; the controller continues from its "
                 "particles_restart.h5 of the same window")
      ->check(CLI::ExistingFile);
  kiln::cli::add_log_level_and_version(app, log_level, "kiln-fluid");
  if (const auto status = kiln::cli::parse(app, argc, argv)) return *status;

  kiln::log::setup("fluid", log_level);
  if (list_models) {
    std::fputs(kiln::fluid::model_catalogue_markdown().c_str(), stdout);
    return 0;
  }
  if (scene.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return 2;
  }
  if (threads > 0) omp_set_num_threads(threads);
  kiln::log::warn_if_threads_spin(omp_get_max_threads());
  options.scene_file = scene;
  kiln::install_stop_handlers();  // Ctrl-C / SIGTERM: stop at the next window with complete files
  return kiln::bridge::run_with_exit_status<kiln::fluid::FluidError>([&] { return run(options); }, 3);
}
