#pragma once
// Small helpers shared by the DEM tests: build a contact model from TOML text and a system around it.
#include <memory>
#include <string>
#include <vector>

#include "contact/registry.hpp"
#include "dem/dem_system.hpp"
#include "kiln/scene/scene_file.hpp"
#include "walls/plane_walls.hpp"

namespace kiln::particles::dem::testing {

inline std::unique_ptr<contact::ContactModel> contact_model(const std::string& body) {
  const auto scene = SceneFile::parse("[contact]\n" + body + "\n", "test.toml");
  return select<contact::ContactModel>(contact::contact_models(), "contact", scene.table("contact"));
}

inline DemSettings settings(double dt, Vec3 gravity = {}) {
  DemSettings s;
  s.time_step_s = dt;
  s.gravity = gravity;
  return s;
}

inline double sphere_mass(double radius, double density) { return 4.0 / 3.0 * M_PI * radius * radius * radius * density; }

inline std::vector<std::unique_ptr<walls::Wall>> floor_at(double z) {
  std::vector<std::unique_ptr<walls::Wall>> w;
  w.push_back(std::make_unique<walls::PlaneWall>(Vec3{0, 0, z}, Vec3{0, 0, 1}));
  return w;
}

}  // namespace kiln::particles::dem::testing
