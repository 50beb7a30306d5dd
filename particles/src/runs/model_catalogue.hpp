#pragma once
// Every selectable model of the particle process, for --list-models and docs/models.md.
#include <string>

namespace kiln::particles {

/// Markdown: one section per model family, built from the registries themselves.
std::string model_catalogue_markdown();

}  // namespace kiln::particles
