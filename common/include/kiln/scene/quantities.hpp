#pragma once
// The allowed range of each physical quantity a scene holds, shared by every reader of it: a
// temperature is checked against the same interval in [particles], [[insertion]], [prescribed_gas],
// [fluid.initial], a fluid inlet and a wall, so that no reader lets through what another refuses.
// docs/scenes.md lists these ranges.
#include "kiln/scene/range.hpp"

namespace kiln::quantity {

/// Temperatures of gas, particles and walls [K]: the span the property correlations and the
/// drying models are used over (an air below 200 K or above 2000 K is outside every one of them).
inline constexpr Range temperature_K = Range::closed(200.0, 2000.0);
/// Absolute gas pressure [Pa].
inline constexpr Range pressure_Pa = Range::closed(1e3, 1e7);
/// Relative humidity p_v / p_sat(T) of a gas (the vapour pressure must also stay below the total
/// pressure: kiln/scene/humidity.hpp).
inline constexpr Range relative_humidity = Range::closed(0.0, 1.0);
/// Mass fraction of a species in a mixture [kg/kg]; a gas of pure vapour (1) is outside the models.
inline constexpr Range mass_fraction = Range::right_open(0.0, 1.0);
/// A speed of gas, particles or walls [m/s], or the size of a velocity vector: about Mach 3 in air,
/// far beyond what an incompressible gas or a DEM contact law describes.
inline constexpr Range speed_m_per_s = Range::closed(0.0, 1000.0);
/// A coordinate [m] of a point of the scene (grid, walls, particles, probes): a dryer is smaller
/// than 10 km, and beyond that a double holds a particle's position to worse than a micrometre.
inline constexpr Range coordinate_m = Range::closed(-1e4, 1e4);
/// A length or size [m] (grid size, radius, wall length).
inline constexpr Range length_m = Range::left_open(0.0, 2e4);
/// A particle diameter [m].
inline constexpr Range particle_diameter_m = Range::closed(1e-7, 1.0);
/// Dry solid mass per particle volume [kg/m3]; 0 is a pure liquid droplet (osmium, the densest
/// element, has 22,600).
inline constexpr Range dry_density_kg_per_m3 = Range::closed(0.0, 3e4);
/// How many particles one [particles] table or one [[insertion]] pack makes: every particle needs
/// about 100 bytes per state array, so 5e7 is about what one machine's memory holds.
inline constexpr Range particle_count = Range::closed(1.0, 5e7);
/// Simulated time [s] (end times, schedule times): 30 years.
inline constexpr Range time_s = Range::closed(0.0, 1e9);
/// A duration [s] that must pass (end time, window, interval).
inline constexpr Range duration_s = Range::left_open(0.0, 1e9);
/// Windows a run may have: a window index must fit a long, and 2e9 windows take years to run.
inline constexpr double max_windows = 2e9;

}  // namespace kiln::quantity
