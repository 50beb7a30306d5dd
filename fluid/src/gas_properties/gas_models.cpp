#include <array>

#include "gas_properties/constant_gas.hpp"
#include "gas_properties/humid_air_gas.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "kiln/scene/quantities.hpp"

namespace kiln::fluid {

ConstantGas::ConstantGas(const Params& p) {
  rho_ = p.number("density_kg_m3", Range::positive());
  mu_ = p.number("viscosity_Pa_s", Range::positive());
  k_ = p.number_or("conductivity_W_mK", 0.026, Range::non_negative());
  cp_ = p.number_or("heat_capacity_J_kgK", 1006.0, Range::positive());
  D_ = p.number_or("vapour_diffusivity_m2_s", 2.5e-5, Range::non_negative());
  pressure_ = p.number_or("pressure_Pa", 101325.0, quantity::pressure_Pa);
}

void ConstantGas::evaluate(std::span<const double>, std::span<double> mu, std::span<double> k,
                           std::span<double> D) const {
  std::fill(mu.begin(), mu.end(), mu_);
  std::fill(k.begin(), k.end(), k_);
  std::fill(D.begin(), D.end(), D_);  // empty D: no vapour equation, nothing to fill
}

HumidAirGas::HumidAirGas(const Params& p) {
  pressure_ = p.number_or("pressure_Pa", 101325.0, quantity::pressure_Pa);
  const double T = p.number_or("reference_temperature_K", 293.15, quantity::temperature_K);
  const double Y = p.number_or("reference_vapour_mass_fraction", 0.0, quantity::mass_fraction);
  rho_ = humid_air::density(T, pressure_, Y);
  cp_ = humid_air::heat_capacity(T, Y);
  gas_constant_ = pressure_ / (rho_ * T);
  law_ = &entry_named_or(vapour_diffusivity_laws(), "vapour diffusivity", p, "vapour_diffusivity", "fuller");
  const std::string form = p.choice_or("density", "reference", {"reference", "ideal_gas", "boussinesq"});
  form_ = form == "ideal_gas" ? DensityForm::ideal_gas : form == "boussinesq" ? DensityForm::boussinesq : DensityForm::constant;
  reference_T_ = T;
  reference_Y_ = Y;
  // the ideal gas linearised about the reference state: d rho/d T = -rho/T, d rho/d Y = rho d ln M/d Y
  drho_dT_ = -rho_ / T;
  const double dY = 1e-6;
  drho_dY_ = (humid_air::density(T, pressure_, std::min(Y + dY, 1.0)) - humid_air::density(T, pressure_, std::max(Y - dY, 0.0))) /
             (std::min(Y + dY, 1.0) - std::max(Y - dY, 0.0));
}

void HumidAirGas::evaluate_density(std::span<const double> T, std::span<const double> Y, double p0,
                                   std::span<double> rho) const {
  if (form_ == DensityForm::ideal_gas) {
    for (std::size_t i = 0; i < T.size(); ++i) rho[i] = humid_air::density(T[i], p0, Y[i]);
    return;
  }
  for (std::size_t i = 0; i < T.size(); ++i)
    rho[i] = rho_ + drho_dT_ * (T[i] - reference_T_) + drho_dY_ * (Y[i] - reference_Y_);
}

void HumidAirGas::evaluate(std::span<const double> T, std::span<double> mu, std::span<double> k,
                           std::span<double> D) const {
  for (std::size_t i = 0; i < T.size(); ++i) {
    mu[i] = air::viscosity(T[i]);
    k[i] = air::conductivity(T[i]);
    if (!D.empty()) D[i] = law_->diffusivity(T[i], pressure_);  // empty: no vapour equation
  }
}

double HumidAirGas::sensible_heat_capacity(double T, double Y, double reference_K) const {
  return humid_air::heat_capacity(0.5 * (T + reference_K), Y);
}

double HumidAirGas::speed_of_sound(double T) const {
  const double gamma = cp_ / (cp_ - gas_constant_);
  return std::sqrt(gamma * gas_constant_ * T);
}

std::optional<std::pair<double, double>> HumidAirGas::fitted_temperatures() const {
  return std::pair{air::fitted_min_temperature, air::fitted_max_temperature};
}

namespace {


constexpr std::array<ModelEntry<GasModel>, 2> table{{
    {"constant", "properties given in the scene (constant density, viscosity, conductivity, c_p, D)",
     "density_kg_m3, viscosity_Pa_s, conductivity_W_mK (0.026), heat_capacity_J_kgK (1006), "
     "vapour_diffusivity_m2_s (2.5e-5), pressure_Pa (101325)",
     "model = \"constant\"\ndensity_kg_m3 = 1.0\nviscosity_Pa_s = 0.01", make<ConstantGas, GasModel>},
    {"humid_air",
     "ideal-gas humid air (kiln::humid_air) at the reference state; Sutherland viscosity and conductivity "
     "of air at the local temperature (kiln::air); vapour diffusivity law by name (kiln::vapour_diffusivity)",
     "pressure_Pa (101325), reference_temperature_K (293.15) and reference_vapour_mass_fraction (0) "
     "fix the reference density and c_p; density (\"reference\": constant, default; \"ideal_gas\": "
     "rho = p_0 M(Y)/(R T) of the local state, low-Mach; \"boussinesq\": the reference density with a "
     "buoyancy density linear in T and Y); vapour_diffusivity (\"fuller\" or \"zhou_2025\", default fuller)",
     "model = \"humid_air\"\nreference_temperature_K = 413.0",
     make<HumidAirGas, GasModel>},
}};

}  // namespace

std::span<const ModelEntry<GasModel>> gas_models() { return table; }


}  // namespace kiln::fluid
