#include <array>

#include "sources/drag_model.hpp"

namespace kiln::fluid {

namespace {
constexpr std::array<ModelEntry<BedDrag>, 3> table{{
    {"ergun", "Ergun (1952) in Gidaspow's form; vertical-powder-dryer-liquid-bridge.txt eq. 3 (eps < 0.8 line)",
     "particle_diameter_m", "model = \"ergun\"\nparticle_diameter_m = 0.003",
     make<FixedBedDrag<ergun_beta>, BedDrag>},
    {"wen_yu", "Wen & Yu (1966) with Schiller-Naumann Cd; vertical-powder-dryer eq. 3 (eps >= 0.8 line), 4, 5",
     "particle_diameter_m", "model = \"wen_yu\"\nparticle_diameter_m = 0.003",
     make<FixedBedDrag<wen_yu_beta>, BedDrag>},
    {"gidaspow", "Gidaspow (1994): Ergun below eps = 0.8, Wen-Yu above; vertical-powder-dryer eq. 3-5, zhou-2025 eq. 3",
     "particle_diameter_m", "model = \"gidaspow\"\nparticle_diameter_m = 0.003",
     make<FixedBedDrag<gidaspow_beta>, BedDrag>},
}};
}  // namespace

std::span<const ModelEntry<BedDrag>> bed_drag_models() { return table; }

}  // namespace kiln::fluid
