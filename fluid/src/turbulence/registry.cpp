#include <array>

#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {

namespace {
constexpr std::array<ModelEntry<TurbulenceModel>, 1> table{{
    {"constant_eddy_viscosity",
     "constant effective viscosity mu_eff = mu + mu_t (no transport equations); heat and vapour by the Reynolds "
     "analogy, k_eff = k + c_p mu_t / Pr_t, rho D_eff = rho D + mu_t / Sc_t (Launder & Spalding 1974)",
     "eddy_viscosity_Pa_s: the added turbulent viscosity; turbulent_prandtl (0.85): k_eff = k + c_p mu_t / Pr_t; "
     "turbulent_schmidt (0.7): rho D_eff = rho D + mu_t / Sc_t",
     "model = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = 1e-3", make<ConstantEddyViscosity, TurbulenceModel>},
}};
}  // namespace

std::span<const ModelEntry<TurbulenceModel>> turbulence_models() { return table; }

}  // namespace kiln::fluid
