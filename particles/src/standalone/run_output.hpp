#pragma once
// The output folder of a run: created if missing, with the scene file as run copied into it.
#include "standalone/run_options.hpp"

namespace kiln::particles {

void prepare_output_dir(const RunOptions& options);

}  // namespace kiln::particles
