#pragma once
// [particles] of a run without DEM motion: how many particles and how their size, temperature
// and moisture are distributed.
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

/// Draws `count` particles from [particles] (seeded, so the same scene gives the same batch).
std::vector<ParticleSpec> particle_specs_from_scene(const SceneFile& scene, bool has_drying);

}  // namespace kiln::particles
