// kiln-fluid: the gas-phase process. Standalone it runs a scene with prescribed porosity and
// sources and writes fields (HDF5 + XDMF), probes and the balance ledger to the output folder.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include "kiln/log/logging.hpp"
#include "kiln/scene/scene_file.hpp"
#include "output/run.hpp"
#include "solver/fluid_solver.hpp"

int main(int argc, char** argv) {
  CLI::App app{"kiln-fluid: volume-averaged gas flow with energy and water vapour on a Cartesian grid.\n"
               "Logs go to stderr; results go to the output folder."};
  kiln::fluid::RunOptions options;
  std::string scene;
  std::string log_level = "info";
  int threads = 0;
  app.add_option("scene", scene, "scene file (TOML)")->check(CLI::ExistingFile);
  app.add_option("--out,-o", options.output_dir, "output folder (created if missing)")->default_str("out");
  app.add_option("--threads,-t", threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")->check(CLI::NonNegativeNumber);
  app.add_flag("--check", options.check_only, "validate the scene and build the solver, run nothing");
  app.add_option("--log-level", log_level, "trace, debug, info, warn or error")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
  app.set_version_flag("--version", fmt::format("kiln-fluid {}", KILN_VERSION));
  CLI11_PARSE(app, argc, argv);

  kiln::log::setup("fluid", log_level);
  if (scene.empty()) {
    std::fputs(app.help().c_str(), stderr);
    return 2;
  }
  if (threads > 0) omp_set_num_threads(threads);
  options.scene_file = scene;
  try {
    return kiln::fluid::run_prescribed(kiln::SceneFile::load(options.scene_file), options);
  } catch (const kiln::SceneError& e) {
    spdlog::error("{}", e.what());
    return 2;
  } catch (const kiln::fluid::FluidError& e) {
    spdlog::error("{}", e.what());
    return 3;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
