#include "runs/model_catalogue.hpp"

#include "cohesion/registry.hpp"
#include "contact/registry.hpp"
#include "contact_heat/registry.hpp"
#include "drag/drag_law.hpp"
#include "drying/drying_model.hpp"
#include "heat/transfer_correlation.hpp"
#include "insertion/insertion.hpp"
#include "ode/batch_integrator.hpp"
#include "state/distribution.hpp"
#include "walls/registry.hpp"

namespace kiln::particles {

std::string model_catalogue_markdown() {
  std::string out = "# Particle-side models\n\nGenerated from the registries by `kiln-particles --list-models`.\n\n";
  out += describe_family(transfer_correlations(), "Gas-particle heat transfer (Nusselt)", "heat_transfer");
  out += describe_family(transfer_correlations(), "Gas-particle mass transfer (Sherwood, by analogy)", "mass_transfer");
  out += describe_family(drying_models(), "Drying", "drying");
  out += describe_family(integrators(), "Particle ODE integrator", "integrator");
  out += describe_family(drag_laws(), "Gas-particle drag (beta of F = beta (u_g - u_p), coupled runs)", "drag");
  out += describe_family(contact::contact_models(), "DEM contact", "contact");
  out += describe_family(walls::wall_types(), "DEM walls (`type = ...`)", "[walls]");
  out += describe_family(insertion::insertion_types(), "DEM insertion (`type = ...`)", "[insertion]");
  out += describe_family(contact_heat::contact_heat_models(), "Contact heat", "contact_heat");
  out += describe_family(cohesion::cohesion_models(), "DEM cohesion (liquid bridges)", "cohesion");
  out += describe_family(Distribution::kinds(), "Per-particle property distributions (any number drawn per particle)",
                         "particles.diameter_m", "distribution");
  return out;
}

}  // namespace kiln::particles
