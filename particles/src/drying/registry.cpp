// The only file to edit when a drying model is added.
#include "drying/constant_rate.hpp"
#include "drying/receding_core.hpp"

namespace kiln::particles {

namespace {
// "none" selects heating only: no drying object, no moisture arrays, no vapour field.
std::unique_ptr<DryingModel> make_none(const Params&) { return nullptr; }

constexpr ModelEntry<DryingModel> models[] = {
    {"none", "heating only (Li-Mason eq. 18 without the latent term)", "", "model = \"none\"", make_none},
    {"constant_rate", "saturated surface, film mass transfer: Li-Mason 2002 eqs. 26-28, 32 (Stefan form)", "",
     "model = \"constant_rate\"", make<ConstantRate, DryingModel>},
    {"receding_core", "Abuaf & Staub 1986 receding wet core: Li-Mason 2002 eqs. 29-31 (closed series form)",
     "crust_porosity [-] (required, (0,1]); crust_tortuosity [-] (2, >= 1)",
     "model = \"receding_core\"\ncrust_porosity = 0.4\ncrust_tortuosity = 2.0", make<RecedingCore, DryingModel>},
};
}  // namespace

std::span<const ModelEntry<DryingModel>> drying_models() { return models; }

}  // namespace kiln::particles
