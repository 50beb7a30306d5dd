#pragma once
// The output folder of a run: created if missing and locked against a second run (kiln/io/run_folder.hpp),
// with the scene file as run copied into it.
#include "kiln/io/run_folder.hpp"
#include "runs/run_options.hpp"

namespace kiln::particles {

/// Hold the returned lock for as long as the run writes into the folder.
[[nodiscard]] RunFolder prepare_output_dir(const RunOptions& options);

}  // namespace kiln::particles
