#pragma once
// The contact model family ([contact] model = "...").
#include <memory>
#include <span>

#include "contact/contact_model.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::particles::contact {

std::span<const ModelEntry<ContactModel>> contact_models();

}  // namespace kiln::particles::contact
