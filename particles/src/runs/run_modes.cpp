#include "runs/run_modes.hpp"

namespace kiln::particles {

namespace {
constexpr RunMode modes[] = {
    {"prescribed_gas", "particles in a uniform prescribed gas, no motion (drying core)", run_prescribed_gas},
    {"dem", "DEM motion without a fluid (contacts, walls, insertion, contact heat)", run_dem},
    {"coupled", "two-way coupled with a fluid through the bridge (kiln-particles is the controller)", run_coupled},
};
}  // namespace

std::span<const RunMode> run_modes() { return modes; }

}  // namespace kiln::particles
