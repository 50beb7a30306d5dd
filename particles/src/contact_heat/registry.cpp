// The only file to edit when a contact heat model is added.
#include "contact_heat/registry.hpp"

#include "contact_heat/conduction.hpp"
#include "contact_heat/gas_gap.hpp"

namespace kiln::particles::contact_heat {

namespace {
std::unique_ptr<ContactHeatModel> make_chaudhuri(const Params& p) { return std::make_unique<Chaudhuri>(p); }

const ModelEntry<ContactHeatModel> kModels[] = {
    {"chaudhuri", "Chaudhuri et al. 2006 static conduction; coke-silo seed (Zhou 2025); rotary-drum seed eq. 45-46",
     "youngs_modulus_Pa, poisson_ratio: only when the contact model has no elastic moduli; uses [material] "
     "solid_conductivity_W_per_mK and the conductivity_W_per_mK of walls with a temperature_K",
     "model = \"chaudhuri\"", make_chaudhuri},
    {"sun_chen", "Sun & Chen 1988 impact conduction; Li-Mason eq. 20-25",
     "none; uses [material] dry_density_kg_per_m3, solid_heat_capacity_J_per_kgK, solid_conductivity_W_per_mK "
     "and the density, heat capacity and conductivity of walls with a temperature_K",
     "model = \"sun_chen\"", make<SunChen, ContactHeatModel>},
    {"wall_conduction", "particle-wall conduction to walls at fixed temperature; rotary-drum seed eq. 45-46",
     "youngs_modulus_Pa, poisson_ratio: only when the contact model has no elastic moduli",
     "model = \"wall_conduction\"", make_wall_conduction},
    {"gas_gap",
     "gas-gap (particle-fluid-particle) conduction through the Rong & Horio 1999 lens with the Batchelor & O'Brien "
     "1977 solid limit; pairs and walls, touching or apart up to lens_ratio x the larger radius; docs/dem.md",
     "gas_conductivity_W_per_mK (default: dry air at the mean surface temperature), lens_ratio (0.05), min_gap_m (0), "
     "solid_contact = \"none\" | \"chaudhuri\" (adds the chaudhuri direct conduction; DEM only)",
     "model = \"gas_gap\"\nsolid_contact = \"chaudhuri\"", make<GasGap, ContactHeatModel>},
};
}  // namespace

std::span<const ModelEntry<ContactHeatModel>> contact_heat_models() { return kModels; }

}  // namespace kiln::particles::contact_heat
