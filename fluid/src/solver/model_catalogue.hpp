#pragma once
// Every registry of kiln-fluid as Markdown: `kiln-fluid --list-models`, appended to docs/models.md.
#include <string>

namespace kiln::fluid {

[[nodiscard]] std::string model_catalogue_markdown();

}  // namespace kiln::fluid
