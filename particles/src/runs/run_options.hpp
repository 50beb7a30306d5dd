#pragma once
// Command-line options every run mode of kiln-particles receives.
#include <filesystem>
#include <string>

namespace kiln::particles {

struct RunOptions {
  std::filesystem::path scene_file;
  std::filesystem::path output_dir;  // results go here; logs go to stderr
  int threads = 0;                   // 0: OpenMP default (all cores)
  bool check_only = false;           // validate the scene, build the models, run nothing
  std::filesystem::path continue_from;  // coupled: particles_restart.h5 to continue from (empty: start at 0)
};

}  // namespace kiln::particles
