#pragma once
// Binary diffusion coefficient of water vapour in air, selectable by name in the scene
// ([gas] vapour_diffusivity = "fuller" or "zhou_2025").
#include <span>
#include <string_view>

namespace kiln {

struct VapourDiffusivityLaw {
  std::string_view name;
  std::string_view reference;
  double (*diffusivity)(double temperature_K, double pressure_Pa);  // m^2/s
};

/// Fuller, Schettler & Giddings, Ind. Eng. Chem. 58 (1966) 18, with the diffusion volumes of
/// Fuller, Ensley & Giddings (1969): air 19.7, water 13.1. About 5 % accuracy for gases.
double fuller_diffusivity(double temperature_K, double pressure_Pa);
/// D = 4.56e-9 T^1.5 m^2/s (zhou-2025-coke-silo-cfd-dem.txt, after its eq. for Sh); the seed
/// gives no pressure dependence, so 1/p scaling from 101325 Pa is applied.
double zhou_2025_diffusivity(double temperature_K, double pressure_Pa);

std::span<const VapourDiffusivityLaw> vapour_diffusivity_laws();
/// The law of that name; throws std::invalid_argument listing the valid names.
const VapourDiffusivityLaw& vapour_diffusivity_law(std::string_view name);

}  // namespace kiln
