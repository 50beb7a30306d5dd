#include "solver/model_catalogue.hpp"

#include "boundaries/boundaries.hpp"
#include "equations/limiters.hpp"
#include "gas_properties/gas_model.hpp"
#include "kiln/properties/vapour_diffusivity.hpp"
#include "sources/drag_model.hpp"
#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {

std::string model_catalogue_markdown() {
  std::string out = "# Gas-side models\n\nGenerated from the registries by `kiln-fluid --list-models`.\n\n";
  out += describe_family(gas_models(), "Gas properties", "fluid.gas");
  out += describe_family(vapour_diffusivity_laws(), "Vapour diffusivity (humid_air gas)", "fluid.gas",
                         "vapour_diffusivity");
  out += describe_family(turbulence_models(), "Turbulence", "fluid.turbulence");
  out += describe_family(bed_drag_models(), "Bed drag (prescribed porosity, beta per volume)", "fluid.prescribed.drag");
  out += describe_family(boundary_types(), "Boundary conditions", "fluid.boundaries", "type");
  out += describe_family(limiters(), "Scalar flux limiter", "fluid.numerics", "scalar_limiter");
  return out;
}

}  // namespace kiln::fluid
