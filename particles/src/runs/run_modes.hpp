#pragma once
// The run modes of kiln-particles, chosen by [run] mode in the scene.
#include <span>
#include <string_view>

#include "kiln/scene/scene_file.hpp"
#include "runs/run_options.hpp"

namespace kiln::particles {

struct RunMode {
  std::string_view name;
  std::string_view description;
  int (*run)(const SceneFile& scene, const RunOptions& options);  // returns the exit code
};

/// Particles in a prescribed, uniform gas without DEM motion (drying-core runs).
int run_prescribed_gas(const SceneFile& scene, const RunOptions& options);
/// DEM without a fluid: packing, settling, drums, hoppers; optional contact heat.
int run_dem(const SceneFile& scene, const RunOptions& options);

/// Two-way coupled with a fluid code attached through the bridge ([coupling]); exit status 3 when the
/// books do not close, 64 + code on a bridge failure.
int run_coupled(const SceneFile& scene, const RunOptions& options);

std::span<const RunMode> run_modes();

}  // namespace kiln::particles
