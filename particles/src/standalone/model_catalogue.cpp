#include "standalone/model_catalogue.hpp"

#include "drying/drying_model.hpp"
#include "heat/transfer_correlation.hpp"
#include "ode/batch_integrator.hpp"

namespace kiln::particles {

std::string model_catalogue_markdown() {
  std::string out = "# Particle-side models\n\nGenerated from the registries by `kiln-particles --list-models`.\n\n";
  out += describe_family(transfer_correlations(), "Gas-particle heat transfer (Nusselt)", "heat_transfer");
  out += describe_family(transfer_correlations(), "Gas-particle mass transfer (Sherwood, by analogy)", "mass_transfer");
  out += describe_family(drying_models(), "Drying", "drying");
  out += describe_family(integrators(), "Particle ODE integrator", "integrator");
  return out;
}

}  // namespace kiln::particles
