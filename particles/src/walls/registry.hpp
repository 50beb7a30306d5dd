#pragma once
// The wall family ([[walls]] type = "...") and the list of walls a scene builds.
#include <memory>
#include <span>
#include <vector>

#include "kiln/registry/model_registry.hpp"
#include "kiln/scene/scene_file.hpp"
#include "walls/wall.hpp"

namespace kiln::particles::walls {

std::span<const ModelEntry<Wall>> wall_types();

/// Builds every [[walls]] block of the scene, in order (none when the scene has no walls).
std::vector<std::unique_ptr<Wall>> walls_from_scene(const SceneFile& scene);

}  // namespace kiln::particles::walls
