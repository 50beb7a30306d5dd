#include <array>

#include "turbulence/k_epsilon.hpp"
#include "turbulence/k_omega_sst.hpp"
#include "turbulence/turbulence_model.hpp"

namespace kiln::fluid {

namespace {
// the keys every k-epsilon row reads (turbulence/k_epsilon.hpp)
#define KILN_K_EPSILON_KEYS                                                                                            \
  "inlet_intensity (0.05): I of the inlets' k = 3/2 (I |U|)^2; inlet_length_scale_m (0.07 x the grid's shortest "    \
  "side): l of epsilon = C_mu^3/4 k^3/2 / l; initial_k_m2_s2, initial_epsilon_m2_s3 (the inlet values at the largest " \
  "inlet or initial speed); max_viscosity_ratio (1e5): mu_t <= ratio x mu; turbulent_prandtl (0.85); "                 \
  "turbulent_schmidt (0.7). Walls: standard wall functions (log law, kappa = 0.41, E = 9.8)"

constexpr std::array<ModelEntry<TurbulenceModel>, 4> table{{
    {"constant_eddy_viscosity",
     "constant effective viscosity mu_eff = mu + mu_t (no transport equations); heat and vapour by the Reynolds "
     "analogy, k_eff = k + c_p mu_t / Pr_t, rho D_eff = rho D + mu_t / Sc_t (Launder & Spalding 1974)",
     "eddy_viscosity_Pa_s: the added turbulent viscosity; turbulent_prandtl (0.85): k_eff = k + c_p mu_t / Pr_t; "
     "turbulent_schmidt (0.7): rho D_eff = rho D + mu_t / Sc_t",
     "model = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = 1e-3", make<ConstantEddyViscosity, TurbulenceModel>},
    {"k_epsilon",
     "standard k-epsilon (Launder & Spalding, Comput. Methods Appl. Mech. Eng. 3 (1974) 269, eq. 2.4-2.7, C_mu = 0.09, "
     "C_1 = 1.44, C_2 = 1.92, sigma_k = 1.0, sigma_e = 1.3) in volume-averaged form, mu_t = rho C_mu k^2/epsilon, "
     "standard wall functions (eq. 2.12-2.15)",
     KILN_K_EPSILON_KEYS, "model = \"k_epsilon\"\ninlet_intensity = 0.05\ninlet_length_scale_m = 0.0056",
     make<StandardKEpsilon, TurbulenceModel>},
    {"realizable_k_epsilon",
     "realizable k-epsilon (Shih, Liou, Shabbir, Yang & Zhu, Computers & Fluids 24 (1995) 227, eq. 11-16, 21-23): "
     "variable C_mu = 1/(A_0 + A_s U* k/epsilon), epsilon equation C_1 S epsilon - C_2 epsilon^2/(k + sqrt(nu "
     "epsilon)), C_2 = 1.9, sigma_k = 1.0, sigma_e = 1.2; volume-averaged, standard wall functions",
     KILN_K_EPSILON_KEYS, "model = \"realizable_k_epsilon\"\ninlet_intensity = 0.05",
     make<RealizableKEpsilon, TurbulenceModel>},
    {"k_omega_sst",
     "shear-stress transport k-omega (Menter, AIAA J. 32 (1994) 1598; Menter, Kuntz & Langtry, Turbulence Heat and Mass "
     "Transfer 4 (2003) 625, eq. 1-4): F1/F2 blending of k-omega near walls and k-epsilon away from them, mu_t = rho "
     "a1 k / max(a1 omega, S F2); volume-averaged; automatic near-wall treatment (omega and u_tau blended between the "
     "viscous sublayer and the log law, y+ from 1 to a few hundred)",
     "inlet_intensity (0.05): I of the inlets' k = 3/2 (I |U|)^2; inlet_length_scale_m (0.07 x the grid's shortest "
     "side): l of omega = k^1/2 / (C_mu^1/4 l); initial_k_m2_s2, initial_omega_1_s (the inlet values at the largest "
     "inlet or initial speed); max_viscosity_ratio (1e5); turbulent_prandtl (0.85); turbulent_schmidt (0.7)",
     "model = \"k_omega_sst\"\ninlet_intensity = 0.05", make<KOmegaSST, TurbulenceModel>},
}};
#undef KILN_K_EPSILON_KEYS
}  // namespace

std::span<const ModelEntry<TurbulenceModel>> turbulence_models() { return table; }

}  // namespace kiln::fluid
