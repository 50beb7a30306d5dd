#pragma once
// The contact heat family ([contact_heat] model = "...").
#include <memory>
#include <span>

#include "contact_heat/contact_heat_model.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::particles::contact_heat {

std::span<const ModelEntry<ContactHeatModel>> contact_heat_models();

}  // namespace kiln::particles::contact_heat
