// The only file to edit when a wall type is added.
#include "walls/registry.hpp"

#include <fmt/format.h>

#include "walls/cylinder_wall.hpp"
#include "walls/mesh_wall.hpp"
#include "walls/plane_walls.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::particles::walls {

namespace {

std::unique_ptr<Wall> make_cylinder(const Params& p) { return std::make_unique<CylinderWall>(p, false); }
std::unique_ptr<Wall> make_drum(const Params& p) { return std::make_unique<CylinderWall>(p, true); }

const ModelEntry<Wall> kTypes[] = {
    {"plane", "one-sided infinite plane", "point_m [m, 3]; normal [3] (towards the particles); thermal keys",
     "type = \"plane\"\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]", make<PlaneWall, Wall>},
    {"box", "inside of an axis-aligned box", "min_m, max_m [m, 3]; open (\"\"): faces left open, e.g. \"z+\"; thermal keys",
     "type = \"box\"\nmin_m = [0, 0, 0]\nmax_m = [0.1, 0.1, 0.2]\nopen = \"z+\"", make<BoxWall, Wall>},
    {"cylinder", "finite cylinder, particles inside or outside",
     "base_m [m, 3]; axis [3]; radius_m; length_m; side (\"inner\"|\"outer\"); caps (false); thermal keys",
     "type = \"cylinder\"\nbase_m = [0, 0, 0]\naxis = [0, 0, 1]\nradius_m = 0.05\nlength_m = 0.2",
     make_cylinder},
    {"drum", "rotating drum with radial baffles (rotary-drum seed, Fig. 4)",
     "base_m; axis; radius_m; length_m; angular_velocity_rad_per_s; caps (true); baffles (0); baffle_height_m; "
     "baffle_thickness_m (0.05 height); baffle_angle_rad (0); thermal keys",
     "type = \"drum\"\nbase_m = [0, 0, 0]\naxis = [0, 1, 0]\nradius_m = 0.15\nlength_m = 0.1\n"
     "angular_velocity_rad_per_s = 1.0\nbaffles = 4\nbaffle_height_m = 0.03",
     make_drum},
    {"mesh", "triangle mesh from STL, ASCII or binary (Ericson 2005 closest point)",
     "file (relative to the scene); scale (1): multiplies the coordinates to metres; translate_m ([0,0,0]); thermal keys",
     "type = \"mesh\"\nfile = \"hopper.stl\"\nscale = 0.001", make<MeshWall, Wall>},
};

}  // namespace

WallThermal read_wall_thermal(const Params& p) {
  WallThermal t;
  if (p.has("temperature_K")) t.temperature_K = p.number("temperature_K", quantity::temperature_K);
  t.conductivity_W_per_mK = p.number_or("conductivity_W_per_mK", 0.0, Range::non_negative());
  t.density_kg_per_m3 = p.number_or("density_kg_per_m3", 0.0, Range::non_negative());
  t.heat_capacity_J_per_kgK = p.number_or("heat_capacity_J_per_kgK", 0.0, Range::non_negative());
  return t;
}

std::span<const ModelEntry<Wall>> wall_types() { return kTypes; }

std::vector<std::unique_ptr<Wall>> walls_from_scene(const SceneFile& scene) {
  std::vector<std::unique_ptr<Wall>> walls;
  if (!scene.has("walls")) return walls;
  for (const auto& p : scene.root().tables("walls")) {
    auto w = select<Wall>(kTypes, "walls", p, "type");
    w->label = fmt::format("[[walls]] #{} ({})", walls.size() + 1, p.string("type"));
    walls.push_back(std::move(w));
  }
  return walls;
}

}  // namespace kiln::particles::walls
