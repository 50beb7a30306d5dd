#pragma once
// The cohesion model family ([cohesion] model = "...").
#include <span>

#include "cohesion/cohesion_model.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::particles::cohesion {

std::span<const ModelEntry<CohesionModel>> cohesion_models();

}  // namespace kiln::particles::cohesion
