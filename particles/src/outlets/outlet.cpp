#include "outlets/outlet.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "kiln/scene/scene_file.hpp"
#include "core/scene_vectors.hpp"

namespace kiln::particles::outlets {

Outlet::Outlet(const Params& p) {
  const auto r = p.table("region");
  plane_ = r.choice("shape", {"box", "plane"}) == "plane";
  if (plane_) {
    point_ = dem::point_of(r, "point_m");
    normal_ = dem::direction_of(r, "normal");
  } else {
    lo_ = dem::point_of(r, "min_m");
    hi_ = dem::point_of(r, "max_m");
    if (!(lo_.x < hi_.x && lo_.y < hi_.y && lo_.z < hi_.z)) r.fail("max_m", "every component must exceed min_m");
  }
  r.reject_unread_keys();
  p.reject_unread_keys();
}

bool Outlet::captures(const Vec3& x) const {
  if (plane_) return dem::dot(x - point_, normal_) > 0;
  return x.x > lo_.x && x.x < hi_.x && x.y > lo_.y && x.y < hi_.y && x.z > lo_.z && x.z < hi_.z;
}

void Outlet::book(const Departure& d) {
  departures.push_back(d);
  ++count;
  mass_kg += d.mass_kg;
  water_kg += d.water_kg;
  enthalpy_J += d.enthalpy_J;
  temperature_mass_sum += d.temperature_K * d.mass_kg;
}

std::size_t remove_departed(dem::DemSystem& dem, std::vector<Outlet>& outlets, const ThermalView& thermal,
                            const std::function<void(std::size_t)>& remove) {
  if (outlets.empty()) return 0;
  std::vector<std::pair<std::size_t, std::size_t>> gone;  // (particle, outlet)
  for (std::size_t i = 0; i < dem.size(); ++i) {
    const Vec3 x = dem.position(i);
    for (std::size_t o = 0; o < outlets.size(); ++o)
      if (outlets[o].captures(x)) {
        gone.emplace_back(i, o);
        break;
      }
  }
  // Book in particle order, remove from the highest index down.
  for (const auto& [i, o] : gone) {
    Departure d;
    d.time_s = dem.time();
    d.id = dem.id(i);
    d.mass_kg = dem.mass(i);
    d.water_kg = thermal.water_kg(i);
    d.enthalpy_J = thermal.enthalpy_J(i);
    d.temperature_K = thermal.temperature_K ? thermal.temperature_K(i) : dem.temperature(i);
    outlets[o].book(d);
  }
  for (auto it = gone.rbegin(); it != gone.rend(); ++it) remove(it->first);
  return gone.size();
}

std::vector<Outlet> outlets_from_scene(const SceneFile& scene) {
  std::vector<Outlet> out;
  if (!scene.has("outlets")) return out;
  for (const auto& p : scene.root().tables("outlets")) {
    out.emplace_back(p);
    out.back().label = fmt::format("[[outlets]] #{}", out.size());
  }
  return out;
}

}  // namespace kiln::particles::outlets
