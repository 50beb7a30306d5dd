#pragma once
// Structure-of-arrays state of every particle, in the DEM's internal (spatially sorted) slot order.
//
// The DEM owns this order: at each neighbour-list rebuild it sorts the slots by grid cell so that
// the particles a contact loop touches lie close in memory. The order the rest of the particle
// process sees (ThermalCore, outputs, coupling) is the external order, mapped by `ext` (slot ->
// external index); see DemSystem.
#include <cstdint>
#include <vector>

#include "core/coloured_array.hpp"
#include "core/vec3.hpp"

namespace kiln::particles::dem {

struct ParticleArrays {
  Array<double> x, y, z;     // position [m]
  Array<double> vx, vy, vz;  // velocity [m/s]
  Array<double> wx, wy, wz;  // angular velocity [rad/s]
  Array<double> fx, fy, fz;  // force of this step [N]
  Array<double> tx, ty, tz;  // torque of this step [N m]
  Array<double> ex, ey, ez;  // external (fluid) force held over a coupling window [N]
  Array<double> radius;      // [m]
  Array<double> mass;        // [kg]
  Array<double> inv_mass;    // 1/mass [1/kg]
  Array<double> inv_inertia; // 1/(2/5 m r^2) [1/(kg m^2)]
  Array<double> temperature; // [K], used by contact heat only
  Array<double> heat_J;      // contact and wall heat received since the window began [J]
  Array<std::int64_t> id;    // persistent particle id (never reused)
  Array<std::int32_t> ext;   // external index of each slot
  // Only with cohesion from the particles' surface water (`liquid`; empty otherwise):
  Array<double> surface_water_kg;  // the particle's surface (constant-rate) water [kg]
  Array<std::int32_t> bridges;     // liquid bridges it holds in this step
  bool liquid = false;

  [[nodiscard]] std::size_t size() const noexcept { return x.size(); }
  [[nodiscard]] Vec3 position(std::size_t s) const noexcept { return {x[s], y[s], z[s]}; }
  [[nodiscard]] Vec3 velocity(std::size_t s) const noexcept { return {vx[s], vy[s], vz[s]}; }
  [[nodiscard]] Vec3 omega(std::size_t s) const noexcept { return {wx[s], wy[s], wz[s]}; }

  /// Appends one slot with zero force, torque and heat.
  void append(const Vec3& position, const Vec3& velocity, const Vec3& omega, double radius_m, double mass_kg,
              double temperature_K, std::int64_t particle_id, std::int32_t external_index);
  /// Sets mass and radius of slot s (and the inverse mass and inertia of a solid sphere).
  void set_mass_radius(std::size_t s, double mass_kg, double radius_m);
  /// Moves the last slot into slot s and shrinks by one.
  void swap_remove(std::size_t s);
  /// Reorders every array: new slot k takes old slot new_to_old[k].
  void permute(const std::vector<std::int32_t>& new_to_old);
};

}  // namespace kiln::particles::dem
