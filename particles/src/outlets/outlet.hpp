#pragma once
// Outlets ([[outlets]] in the scene): particles whose centre enters the outlet region leave the
// run, and the outlet books what left (count, mass, water, enthalpy, mean temperature) so that the
// mass and energy ledgers close.
//   region = {shape = "box", min_m, max_m}             remove inside the box
//   region = {shape = "plane", point_m, normal}       remove beyond the plane (where (x - p).n > 0)
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"
#include "kiln/scene/scene_file.hpp"

namespace kiln::particles::outlets {

using dem::Vec3;

/// One particle that left.
struct Departure {
  double time_s = 0;
  std::int64_t id = 0;
  double mass_kg = 0, water_kg = 0, temperature_K = 0, enthalpy_J = 0;
};

/// What the thermal side knows about particle i (water and enthalpy are 0 without a drying core).
struct ThermalView {
  std::function<double(std::size_t)> water_kg = [](std::size_t) { return 0.0; };
  std::function<double(std::size_t)> enthalpy_J = [](std::size_t) { return 0.0; };
  std::function<double(std::size_t)> temperature_K;  // default: the DEM's temperature
};

class Outlet {
 public:
  explicit Outlet(const Params& p);
  /// True when particle centre x is inside the outlet.
  [[nodiscard]] bool captures(const Vec3& x) const;

  std::string label;
  std::vector<Departure> departures;  // since the last flush
  std::int64_t count = 0;
  double mass_kg = 0, water_kg = 0, enthalpy_J = 0, temperature_mass_sum = 0;  // totals

  void book(const Departure& d);

 private:
  bool plane_ = false;
  Vec3 lo_, hi_, point_, normal_;
};

/// Finds the particles that entered an outlet, books them and calls `remove(i)` for each, highest
/// index first (so swap_remove on the DEM and ThermalCore keeps the remaining indices valid).
/// Returns how many left.
std::size_t remove_departed(dem::DemSystem& dem, std::vector<Outlet>& outlets, const ThermalView& thermal,
                            const std::function<void(std::size_t)>& remove);

std::vector<Outlet> outlets_from_scene(const SceneFile& scene);

}  // namespace kiln::particles::outlets
