#pragma once
// Scene tables of the small DEM beds the tests pour: soft Hertz-Mindlin beads (E = 5 MPa, nu = 0.3:
// a contact stiff enough for mm beads yet at a DEM step of 2e-5 s), a box of walls from the origin,
// beads packed into a box region from the origin.
#include <array>
#include <fmt/format.h>
#include <string>

namespace kiln::particles::testing {

/// [dem] at time step `step_s` (scene text, "2e-5") with a neighbour skin of 0.5 mm; `extra` adds keys.
inline std::string dem_table(const std::string& step_s, const std::string& extra = "") {
  return "[dem]\ntime_step_s = " + step_s + "\nneighbour_skin_m = 0.0005\n" + extra;
}

/// [material] of beads of the given dry density [kg/m3].
inline std::string dry_density(double kg_per_m3) { return fmt::format("[material]\ndry_density_kg_per_m3 = {}\n", kg_per_m3); }

/// [contact] Hertz-Mindlin of soft beads with the given restitution and friction; `extra` adds keys.
inline std::string soft_hertz_mindlin(double restitution, double friction, const std::string& extra = "") {
  return fmt::format(
      "[contact]\nmodel = \"hertz_mindlin\"\nyoungs_modulus_Pa = 5e6\npoisson_ratio = 0.3\nrestitution = {}\n"
      "friction = {}\n{}",
      restitution, friction, extra);
}

/// [[walls]]: a closed box from the origin to `corner` [m].
inline std::string box_walls(std::array<double, 3> corner) {
  return fmt::format("[[walls]]\ntype = \"box\"\nmin_m = [0, 0, 0]\nmax_m = [{}, {}, {}]\n", corner[0], corner[1], corner[2]);
}

/// [[walls]]: the floor z = 0 at a fixed temperature [K] and conductivity [W/(m K)].
inline std::string hot_floor(double temperature_K, double conductivity_W_per_mK) {
  return fmt::format(
      "[[walls]]\ntype = \"plane\"\npoint_m = [0, 0, 0]\nnormal = [0, 0, 1]\ntemperature_K = {}\nconductivity_W_per_mK = {}\n",
      temperature_K, conductivity_W_per_mK);
}

/// [[insertion]] type = "pack": `count` beads of `diameter` (a number or a distribution table, as
/// scene text) in the box region from the origin to `corner` [m]; `extra` adds keys.
inline std::string pack(int count, const std::string& diameter, std::array<double, 3> corner, const std::string& extra = "") {
  return fmt::format(
      "[[insertion]]\ntype = \"pack\"\ncount = {}\ndiameter_m = {}\n{}region = {{shape = \"box\", min_m = [0, 0, 0], "
      "max_m = [{}, {}, {}]}}\n",
      count, diameter, extra, corner[0], corner[1], corner[2]);
}

}  // namespace kiln::particles::testing
