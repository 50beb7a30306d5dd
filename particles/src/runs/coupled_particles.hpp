#pragma once
// The particles of a coupled run: moved by the DEM when the scene has [dem] (placed by
// [[insertion]], removed by [[outlets]]), or fixed where [particles] puts them (a list of positions
// or a region), for a particle in a flow-through box or a fixed bed. A thermal core follows them
// when the scene names a thermal model ([heat_transfer], [drying], [contact_heat]) or, without
// DEM, gives a [material]. Index i is the same particle in the DEM, the thermal core and the
// coupling (all three append at the end and swap-remove).
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "contact_heat/static_bed.hpp"
#include "runs/dem_scene.hpp"
#include "kiln/scene/scene_file.hpp"
#include "thermal/thermal_core.hpp"

namespace kiln::particles {

using dem::Vec3;

/// [[zones]]: a named box whose particles get their own curves in zones.csv.
struct Zone {
  std::string name;
  Vec3 lo, hi;
  [[nodiscard]] bool contains(const Vec3& x) const {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  }
};
std::vector<Zone> zones_from_scene(const SceneFile& scene);

/// The box [fluid.grid] gives kiln-fluid (origin_m, origin_m + size_m), for a scene check before any
/// fluid announces its cells; nullopt without a readable [fluid.grid] (the fluid's check reports it).
std::optional<std::pair<Vec3, Vec3>> kiln_fluid_grid_box(const SceneFile& scene);

class CoupledParticles {
 public:
  /// `check_only`: a scene check, which checks the thermal state of every particle without holding it.
  static CoupledParticles from_scene(const SceneFile& scene, bool check_only = false);

  [[nodiscard]] bool moving() const noexcept { return dem.has_value(); }
  [[nodiscard]] std::size_t size() const noexcept { return dem ? dem->system->size() : fixed_.size(); }
  /// Current positions, velocities (zero without DEM) and diameters, in particle order.
  void gather(std::vector<Vec3>& x, std::vector<Vec3>& v, std::vector<double>& d) const;

  /// Runs the inserters over [t, t + dt]: appends to the thermal core and calls added(first, count).
  void insert(double t, double dt, const std::function<void(std::size_t, std::size_t)>& added);
  /// Hands the thermal state (temperature, mass, diameter) back to the DEM after a window.
  void sync_dem();
  /// Positions of particles without DEM (x, y, z of each; empty with DEM), for restart files;
  /// restore_fixed() takes them back (they must be as many as the scene places).
  [[nodiscard]] std::vector<double> fixed_xyz() const;
  void restore_fixed(const std::vector<double>& xyz);

  /// Refuses fixed particles (a SceneError at their [particles] key) that do not reach into the box
  /// lo..hi of the fluid's cells (a centre more than the largest radius outside); `whose` names the
  /// box ("the fluid's cells"). DEM particles move and are not checked.
  void check_inside(const SceneFile& scene, const Vec3& lo, const Vec3& hi, const std::string& whose) const;

  /// Contact heat of fixed particles ([contact_heat] without [dem]): the heat rate [W] into each
  /// particle at the thermal core's temperatures, with the gas temperature each particle sees
  /// (particle order, or empty); returns the sum of |q| over the pairs. Null without it.
  [[nodiscard]] bool has_static_heat() const noexcept { return static_bed_ != nullptr; }
  double static_heat_W(std::span<const double> gas_temperature_K, std::vector<double>& heat_W) const;

  std::optional<dem::DemScene> dem;
  std::optional<ThermalCore> thermal;

 private:
  std::vector<Vec3> fixed_;
  std::vector<double> fixed_diameter_;  // without a thermal core
  double max_radius_m_ = 0;              // of the fixed particles
  std::unique_ptr<contact_heat::ContactHeatModel> static_model_;  // [contact_heat] of a fixed bed
  std::unique_ptr<contact_heat::StaticBed> static_bed_;           // its neighbour list, built once
};

}  // namespace kiln::particles
