// The only file to edit when a contact model is added.
#include "contact/registry.hpp"

#include "contact/hertz_mindlin.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "contact/walton_hysteresis.hpp"

namespace kiln::particles::contact {

namespace {
const ModelEntry<ContactModel> kModels[] = {
    {"linear_spring_dashpot", "Cundall & Strack 1979; Li-Mason eq. 1-3 (damping from restitution, Tsuji 1992)",
     "normal_stiffness_N_per_m [N/m]; restitution [-] in (0,1]; tangential_stiffness_ratio [-] (2/7); "
     "wall_normal_stiffness_N_per_m (normal_stiffness_N_per_m); wall_restitution (restitution)"
     "; friction, rolling_friction, wall_friction, wall_rolling_friction",
     "model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 1e4\nrestitution = 0.8\nfriction = 0.4",
     make<LinearSpringDashpot, ContactModel>},
    {"hertz_mindlin", "Hertz-Mindlin with damping: rotary-drum seed eq. 7-16 (EDEM, LIGGGHTS hertz/history)",
     "youngs_modulus_Pa [Pa]; poisson_ratio [-]; restitution [-] in (0,1]; wall_youngs_modulus_Pa, "
     "wall_poisson_ratio, wall_restitution (particle values); friction, rolling_friction, wall_friction, "
     "wall_rolling_friction",
     "model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e7\npoisson_ratio = 0.25\nrestitution = 0.8\n"
     "friction = 0.4\nrolling_friction = 0.05",
     make<HertzMindlin, ContactModel>},
    {"walton_hysteresis", "Walton 1993 linear hysteresis; Rocky seed eq. 4-14",
     "loading_stiffness_modulus_Pa [Pa] (E_p, K_nl = E_p L_p); restitution [-]; "
     "wall_loading_stiffness_modulus_Pa (E_b, default E_p); friction (static); dynamic_friction (friction); "
     "wall_friction, wall_dynamic_friction, rolling_friction, wall_rolling_friction, wall_restitution",
     "model = \"walton_hysteresis\"\nloading_stiffness_modulus_Pa = 1e6\nrestitution = 0.7\nfriction = 0.5\n"
     "dynamic_friction = 0.4",
     make<WaltonHysteresis, ContactModel>},
};
}  // namespace

std::span<const ModelEntry<ContactModel>> contact_models() { return kModels; }

}  // namespace kiln::particles::contact
