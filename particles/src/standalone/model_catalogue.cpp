#include "standalone/model_catalogue.hpp"

namespace kiln::particles {

std::string model_catalogue_markdown() { return "# Particle-side models\n\n"; }

}  // namespace kiln::particles
