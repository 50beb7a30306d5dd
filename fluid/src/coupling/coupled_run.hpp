#pragma once
// The coupled run of kiln-fluid ([run] mode = "coupled"): the fluid side of a two-way coupled run,
// attached through the bridge to the controller (kiln-particles). See coupled_run.cpp.
#include "kiln/scene/scene_file.hpp"
#include "output/run.hpp"

namespace kiln::fluid {

/// Builds the solver from [fluid], the bridge settings from [coupling] (run folder = options.output_dir),
/// rejects unknown keys; with check_only stops there (no connection). Otherwise connects and runs
/// the controller's windows until its GOODBYE. Returns the exit code: 0, or kiln::stopped_exit_status
/// after a stop request. Bridge failures throw kiln::bridge::BridgeError (after the files are complete).
int run_coupled(const SceneFile& scene, const RunOptions& options);

}  // namespace kiln::fluid
