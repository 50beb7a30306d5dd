#include "kiln/bridge/fields.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kiln::bridge {

namespace {

using D = Direction;
constexpr double inf = std::numeric_limits<double>::infinity();
// Ranges: what no gas in a dryer (and no source from particles) can be. Velocity: 10 km/s is Mach 30
// in air at 300 K. Pressure gradient: 100 bar across 1 mm. Temperature: below 50 K the gases of a
// dryer are liquid or solid, above 10,000 K a plasma. Density: 1000 kg/m3 is a liquid's. Viscosity:
// gases have 1e-5 .. 1e-4 Pa s, 0.01 Pa s is an oil's. Pressure: absolute, above 0 and below 1000 bar.
// Solid fraction: the gas needs a volume, so below 1. Drag coefficient: beta >= 0 (drag slows the gas
// relative to the particles). The other sources may have either sign and need only be finite.
constexpr ValueRange finite{};
constexpr ValueRange symmetric(double bound) { return {-bound, bound}; }
constexpr ValueRange positive_up_to(double bound) { return {0.0, bound, true, false}; }

// PROTOCOL.md section 5 and python/kiln_bridge/catalogue.py list the same table;
// bridge/tests/message/catalogue_test.cpp keeps the three equal.
constexpr std::array<CatalogueEntry, 13> entries{{
    {"gas_velocity", 3, "m/s", D::fluid_to_particles, "interstitial gas velocity u_g", symmetric(1e4)},
    {"gas_pressure_gradient", 3, "Pa/m", D::fluid_to_particles, "grad p of the gas", symmetric(1e10)},
    {"gas_temperature", 1, "K", D::fluid_to_particles, "gas temperature T_g", {50.0, 1e4}},
    {"vapour_mass_fraction", 1, "kg/kg", D::fluid_to_particles, "water vapour mass fraction Y_v", {0.0, 1.0}},
    {"gas_density", 1, "kg/m3", D::fluid_to_particles, "gas density rho_g", positive_up_to(1e3)},
    {"gas_viscosity", 1, "Pa s", D::fluid_to_particles, "dynamic viscosity mu_g", positive_up_to(1e-2)},
    {"gas_pressure", 1, "Pa", D::fluid_to_particles, "gas pressure p", positive_up_to(1e8)},
    {"solid_volume_fraction", 1, "1", D::particles_to_fluid, "window-averaged solid fraction; gas fraction = 1 - it",
     {0.0, 1.0, false, true}},
    {"drag_coefficient", 1, "kg/(m3 s)", D::particles_to_fluid,
     "implicit drag beta: gas momentum source = drag_momentum_explicit - beta u_g", {0.0, inf}},
    {"drag_momentum_explicit", 3, "N/m3", D::particles_to_fluid, "explicit part of the drag momentum source on the gas",
     finite},
    {"heat_source", 1, "W/m3", D::particles_to_fluid, "convective heat into the gas", finite},
    {"vapour_source", 1, "kg/(m3 s)", D::particles_to_fluid, "evaporated water into the gas", finite},
    {"vapour_enthalpy_source", 1, "W/m3", D::particles_to_fluid, "enthalpy carried by the evaporated vapour", finite},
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

std::string ValueRange::describe(std::string_view unit) const {
  const std::string u = unit.empty() || unit == "1" ? "" : fmt::format(" {}", unit);
  const bool low = std::isfinite(lowest), high = std::isfinite(highest);
  if (low && high)
    return fmt::format("finite and in {}{:g}, {:g}{}{}", lowest_open ? '(' : '[', lowest, highest, highest_open ? ')' : ']', u);
  if (low) return fmt::format("finite and {} {:g}{}", lowest_open ? ">" : ">=", lowest, u);
  if (high) return fmt::format("finite and {} {:g}{}", highest_open ? "<" : "<=", highest, u);
  return "finite";
}

ValueRange value_range(std::string_view name) noexcept {
  const auto it = std::ranges::find(entries, name, &CatalogueEntry::name);
  return it == entries.end() ? ValueRange{} : it->range;
}

std::optional<std::size_t> first_value_outside(std::span<const double> values, const ValueRange& range) noexcept {
  // One branch-free pass in the common case (everything fine); the index only when something is not.
  bool all = true;
  for (const double v : values) all &= range.contains(v);
  if (all) return std::nullopt;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!range.contains(values[i])) return i;
  return std::nullopt;
}

std::string describe(const FieldSpec& f) {
  return fmt::format("{} [{} x {}, {}]", f.name, f.components, f.unit.empty() ? "-" : f.unit,
                     f.location == Location::cell ? "cell" : "particle");
}

}  // namespace kiln::bridge
