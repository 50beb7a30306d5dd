#include "standalone/run_modes.hpp"

namespace kiln::particles {

int run_prescribed_gas(const SceneFile& scene, const RunOptions&) {
  scene.table("run").fail("mode", "the 'prescribed_gas' run mode is not built yet");
}

}  // namespace kiln::particles
