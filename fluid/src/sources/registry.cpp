// The only file of fluid/ to edit when a bed drag law is added (the law itself goes into common,
// kiln/correlations/drag.hpp: docs/developing.md, "Adding a drag law").
#include <array>

#include "sources/drag_model.hpp"

namespace kiln::fluid {

namespace {
template <double (*Beta)(double, double, double, double)>
constexpr auto bed = make<FixedBedDrag<Beta>, BedDrag>;

constexpr std::array<ModelEntry<BedDrag>, 3> table{{
    {"ergun", "Ergun (1952) in Gidaspow's form, eq. 5.67; vertical-powder-dryer-liquid-bridge.txt eq. 3 (eps < 0.8 line)",
     "particle_diameter_m [m]: diameter of the bed's spheres", "model = \"ergun\"\nparticle_diameter_m = 0.003",
     bed<drag::ergun_beta>},
    {"wen_yu",
     "Wen & Yu (1966), Gidaspow 1994 eq. 5.68; vertical-powder-dryer eq. 3 (eps >= 0.8 line), 4, 5; the same "
     "equation as [drag] wen_yu, per volume",
     "particle_diameter_m [m]: diameter of the bed's spheres", "model = \"wen_yu\"\nparticle_diameter_m = 0.003",
     bed<drag::wen_yu_beta>},
    {"gidaspow", "Gidaspow (1994) eq. 5.67-5.68: Ergun below eps = 0.8, Wen-Yu above; vertical-powder-dryer eq. 3-5, "
     "zhou-2025 eq. 3",
     "particle_diameter_m [m]: diameter of the bed's spheres", "model = \"gidaspow\"\nparticle_diameter_m = 0.003",
     bed<drag::gidaspow_beta>},
}};
}  // namespace

std::span<const ModelEntry<BedDrag>> bed_drag_models() { return table; }

}  // namespace kiln::fluid
