// Placeholder until the DEM engine lands (issue 3): the mode is listed but refuses to run.
#include <stdexcept>

#include "standalone/run_modes.hpp"

namespace kiln::particles {

int run_dem(const SceneFile& scene, const RunOptions&) {
  scene.table("run").fail("mode", "the 'dem' run mode is not built yet");
}

}  // namespace kiln::particles
