#pragma once
// The prescribed-sources run of kiln-fluid: porosity and sources from the scene (or an HDF5 file),
// [run] end_time_s of simulated time, results in the output folder.
#include <filesystem>

#include "kiln/scene/scene_file.hpp"

namespace kiln::fluid {

struct RunOptions {
  std::filesystem::path scene_file;
  std::filesystem::path output_dir = "out";
  bool check_only = false;
  std::filesystem::path continue_from;  // coupled: fluid_restart.h5 to continue from (empty: start at 0)
};

/// Builds everything, rejects unknown keys; with check_only stops there. Returns the exit code.
int run_prescribed(const SceneFile& scene, const RunOptions& options);

}  // namespace kiln::fluid
