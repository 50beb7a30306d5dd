#pragma once
// A wall the particles collide with ([[walls]] type = "..." in the scene). A wall is made of
// elements (a plane has one, a box six, a mesh one per triangle); the DEM lists the elements near
// each particle at every neighbour rebuild and asks the wall for the contact points each step.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/force_context.hpp"
#include "kiln/scene/params.hpp"

namespace kiln::particles::walls {

using dem::Vec3;
using dem::WallContactPoint;

/// Thermal side of a wall for contact heat: a wall without a temperature is adiabatic.
struct WallThermal {
  std::optional<double> temperature_K;
  double conductivity_W_per_mK = 0;
  double density_kg_per_m3 = 0;
  double heat_capacity_J_per_kgK = 0;
};

class Wall {
 public:
  virtual ~Wall() = default;
  /// Appends the elements whose surface may come within `reach` of the point x.
  virtual void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const = 0;
  /// Contact points of a sphere (centre x, radius r) with the listed elements of this wall.
  virtual void contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                        std::span<WallContactPoint> out) const = 0;
  /// Moves the wall to time t (rotating drums); static walls ignore it.
  virtual void move_to(double /*t_s*/) {}
  /// Largest speed of any point of the wall surface [m/s] (for the neighbour-list skin).
  [[nodiscard]] virtual double max_surface_speed() const { return 0.0; }
  /// True when a particle centred at x is on the wrong side of this wall: behind a plane, beyond a
  /// closed face of a box, outside the bore of an inner cylinder. A mesh has no inside: never.
  [[nodiscard]] virtual bool outside(const Vec3& /*x*/) const { return false; }

  WallThermal thermal;
  std::string label;  // "[[walls]] #k (type)" for messages and the ledger
};

/// Reads the optional thermal keys of a [[walls]] table (temperature_K, conductivity_W_per_mK, ...).
WallThermal read_wall_thermal(const Params& p);

/// Contact point of a sphere with an infinite one-sided plane through `point` with unit `normal`;
/// touching while the centre lies less than r in front of the plane and less than r/2 behind it (a
/// centre further behind has passed the wall, so back-to-back planes do not push each other's
/// particles).
inline WallContactPoint plane_contact(const Vec3& point, const Vec3& normal, const Vec3& x, double r) {
  WallContactPoint c;
  const double d = dem::dot(x - point, normal);
  c.normal = normal;
  c.distance = d;
  c.touching = d < r && d > -0.5 * r;
  return c;
}

}  // namespace kiln::particles::walls
