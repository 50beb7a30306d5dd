#pragma once
// The per-cell fields the particle side sends to the gas (window averages, compact cell order,
// vectors interleaved x, y, z per cell). Names are the bridge's canonical names.
#include <array>
#include <span>
#include <string_view>

namespace kiln::fluid {

struct FieldInfo {
  std::string_view name;
  int components;
  std::string_view unit;
};

inline constexpr std::array<FieldInfo, 6> particle_source_fields{{
    {"solid_volume_fraction", 1, "1"},
    {"drag_coefficient", 1, "kg/(m3 s)"},      // beta: the gas feels -beta * u_gas (implicit)
    {"drag_momentum_explicit", 3, "N/m3"},     // ... plus this explicit part (beta * v_particles + other forces)
    {"heat_source", 1, "W/m3"},                // heat to the gas
    {"vapour_source", 1, "kg/(m3 s)"},         // water vapour to the gas
    {"vapour_enthalpy_source", 1, "W/m3"},     // enthalpy that vapour brings (h relative to 298.15 K)
}};

/// One span per field; an empty span means "zero" (for solid_volume_fraction: "unchanged").
struct ParticleSources {
  std::span<const double> solid_volume_fraction{};
  std::span<const double> drag_coefficient{};
  std::span<const double> drag_momentum_explicit{};
  std::span<const double> heat_source{};
  std::span<const double> vapour_source{};
  std::span<const double> vapour_enthalpy_source{};
};

inline constexpr std::array<FieldInfo, 7> gas_field_infos{{
    {"gas_velocity", 3, "m/s"},
    {"gas_pressure_gradient", 3, "Pa/m"},
    {"gas_temperature", 1, "K"},
    {"vapour_mass_fraction", 1, "kg/kg"},
    {"gas_density", 1, "kg/m3"},
    {"gas_viscosity", 1, "Pa s"},
    {"gas_pressure", 1, "Pa"},
}};

}  // namespace kiln::fluid
