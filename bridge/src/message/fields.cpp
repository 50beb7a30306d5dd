#include "kiln/bridge/fields.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kiln::bridge {

namespace {

using D = Direction;
// PROTOCOL.md section 5 and python/kiln_bridge/catalogue.py list the same table;
// bridge/tests/message/catalogue_test.cpp keeps the three equal.
constexpr std::array<CatalogueEntry, 13> entries{{
    {"gas_velocity", 3, "m/s", D::fluid_to_particles, "interstitial gas velocity u_g"},
    {"gas_pressure_gradient", 3, "Pa/m", D::fluid_to_particles, "grad p of the gas"},
    {"gas_temperature", 1, "K", D::fluid_to_particles, "gas temperature T_g"},
    {"vapour_mass_fraction", 1, "kg/kg", D::fluid_to_particles, "water vapour mass fraction Y_v"},
    {"gas_density", 1, "kg/m3", D::fluid_to_particles, "gas density rho_g"},
    {"gas_viscosity", 1, "Pa s", D::fluid_to_particles, "dynamic viscosity mu_g"},
    {"gas_pressure", 1, "Pa", D::fluid_to_particles, "gas pressure p"},
    {"solid_volume_fraction", 1, "1", D::particles_to_fluid, "window-averaged solid fraction; gas fraction = 1 - it"},
    {"drag_coefficient", 1, "kg/(m3 s)", D::particles_to_fluid,
     "implicit drag beta: gas momentum source = drag_momentum_explicit - beta u_g"},
    {"drag_momentum_explicit", 3, "N/m3", D::particles_to_fluid, "explicit part of the drag momentum source on the gas"},
    {"heat_source", 1, "W/m3", D::particles_to_fluid, "convective heat into the gas"},
    {"vapour_source", 1, "kg/(m3 s)", D::particles_to_fluid, "evaporated water into the gas"},
    {"vapour_enthalpy_source", 1, "W/m3", D::particles_to_fluid, "enthalpy carried by the evaporated vapour"},
}};

}  // namespace

std::span<const CatalogueEntry> catalogue() noexcept { return entries; }

FieldSpec catalogue_field(std::string_view name) {
  const auto it = std::ranges::find(entries, name, &CatalogueEntry::name);
  if (it == entries.end()) {
    std::vector<std::string_view> names;
    for (const auto& e : entries) names.push_back(e.name);
    throw std::invalid_argument(fmt::format("'{}' is not a catalogue field; valid: {}", name, fmt::join(names, ", ")));
  }
  return FieldSpec{std::string(it->name), Location::cell, it->components, std::string(it->unit)};
}

std::vector<FieldSpec> catalogue_fields(std::initializer_list<std::string_view> names) {
  std::vector<FieldSpec> out;
  for (auto n : names) out.push_back(catalogue_field(n));
  return out;
}

std::vector<FieldRead> catalogue_reads(std::initializer_list<std::string_view> names, Need need) {
  std::vector<FieldRead> out;
  for (auto n : names) out.push_back({catalogue_field(n), need});
  return out;
}

std::string describe(const FieldSpec& f) {
  return fmt::format("{} [{} x {}, {}]", f.name, f.components, f.unit.empty() ? "-" : f.unit,
                     f.location == Location::cell ? "cell" : "particle");
}

}  // namespace kiln::bridge
