#include <array>

#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {

namespace {
constexpr std::array<ModelEntry<TurbulenceModel>, 1> table{{
    {"constant_eddy_viscosity", "constant effective viscosity mu_eff = mu + mu_t (no transport equations)",
     "eddy_viscosity_Pa_s: the added turbulent viscosity", "model = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = 1e-3",
     make<ConstantEddyViscosity, TurbulenceModel>},
}};
}  // namespace

std::span<const ModelEntry<TurbulenceModel>> turbulence_models() { return table; }

}  // namespace kiln::fluid
