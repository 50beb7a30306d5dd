#include "kiln/properties/vapour_diffusivity.hpp"

#include <cmath>

#include "kiln/registry/model_registry.hpp"
#include "kiln/units/constants.hpp"

namespace kiln {

double fuller_diffusivity(double T, double p) {
  constexpr double M_air = 28.9655;  // g/mol
  constexpr double M_h2o = 18.0153;  // g/mol
  constexpr double V_air = 19.7;     // diffusion volumes, Fuller et al. 1969
  constexpr double V_h2o = 13.1;
  const double p_atm = p / constants::standard_pressure;
  const double sum_v = std::cbrt(V_air) + std::cbrt(V_h2o);
  const double D_cm2_per_s = 1.0e-3 * std::pow(T, 1.75) * std::sqrt(1.0 / M_air + 1.0 / M_h2o) / (p_atm * sum_v * sum_v);
  return D_cm2_per_s * 1.0e-4;
}

double zhou_2025_diffusivity(double T, double p) {
  return 4.56e-9 * std::pow(T, 1.5) * constants::standard_pressure / p;
}

namespace {
constexpr VapourDiffusivityLaw laws[] = {
    {"fuller", "Fuller, Schettler & Giddings 1966; diffusion volumes of Fuller et al. 1969", fuller_diffusivity},
    {"zhou_2025", "D = 4.56e-9 T^1.5 (zhou-2025-coke-silo-cfd-dem.txt, Sherwood section)", zhou_2025_diffusivity},
};
}  // namespace

std::span<const VapourDiffusivityLaw> vapour_diffusivity_laws() { return laws; }

const VapourDiffusivityLaw& vapour_diffusivity_law(std::string_view name) {
  return entry_named(vapour_diffusivity_laws(), "vapour diffusivity", name);
}

}  // namespace kiln
