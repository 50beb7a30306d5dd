// kiln-particles: the particle process. The scene's [run] mode picks standalone prescribed-gas runs,
// standalone DEM, or (with a fluid attached through the bridge) a coupled run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <vector>

#include "kiln/bridge/process_exit.hpp"
#include "kiln/cli/solver_command_line.hpp"
#include "kiln/log/logging.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/model_catalogue.hpp"
#include "runs/run_modes.hpp"

namespace {

std::vector<std::string> mode_names() {
  std::vector<std::string> names;
  for (const auto& m : kiln::particles::run_modes()) names.emplace_back(m.name);
  return names;
}

int run(const kiln::particles::RunOptions& options) {
  const auto scene = kiln::SceneFile::load(options.scene_file);
  scene.check_tables();
  const auto run_table = scene.table("run");
  const std::string mode = run_table.choice("mode", mode_names());
  const auto modes = kiln::particles::run_modes();
  const auto it = std::ranges::find(modes, std::string_view{mode}, &kiln::particles::RunMode::name);
  spdlog::info("scene {}: mode {} ({})", options.scene_file.string(), it->name, it->description);
  return it->run(scene, options);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kiln-particles: per-particle heat, moisture and DEM motion for kiln drying simulations.\n"
               "Logs go to stderr; results go to the output folder."};
  kiln::particles::RunOptions options;
  std::string log_level = "info";
  bool list_models = false;
  std::string scene;
  app.add_option("scene", scene, "scene file (TOML)")->check(CLI::ExistingFile);
  app.add_option("--out,-o", options.output_dir, "output folder (created if missing)")->default_str("out");
  app.add_option("--threads,-t", options.threads, "OpenMP threads (0: all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--check", options.check_only, "validate the scene and build its models, run nothing");
  app.add_option("--continue-from", options.continue_from,
                 "coupled runs: continue from this particles_restart.h5 (written when a run stops on request, or "
                 "every [run] restart_interval_s), appending to the outputs in --out; the fluid continues from its "
                 "fluid_restart.h5 of the same window")
      ->check(CLI::ExistingFile);
  app.add_flag("--list-models", list_models, "print every selectable model with its reference and parameters");
  kiln::cli::add_log_level_and_version(app, log_level, "kiln-particles");
  if (const auto status = kiln::cli::parse(app, argc, argv)) return *status;

  kiln::log::setup("particles", log_level);
  kiln::log::warn_if_threads_spin(options.threads > 0 ? options.threads : omp_get_max_threads());
  if (list_models) {
    std::fputs(kiln::particles::model_catalogue_markdown().c_str(), stdout);
    return 0;
  }
  if (scene.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return 2;
  }
  options.scene_file = scene;
  if (options.output_dir.empty()) options.output_dir = "out";
  return kiln::bridge::run_with_exit_status([&] { return run(options); });
}
