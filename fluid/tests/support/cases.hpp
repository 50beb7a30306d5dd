#pragma once
// Scene texts and helpers shared by the fluid tests.
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "boundaries/boundaries.hpp"
#include "kiln/scene/scene_file.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid::testing {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Pieces of the scene texts the fluid tests build their cases from.
inline const std::string wall = R"(type = "wall")", symmetry = R"(type = "symmetry")",
                         periodic = R"(type = "periodic")", outlet = R"(type = "outlet")";

/// The [fluid.boundaries] table; each side the body of its inline table, x_min to z_max:
/// boundaries({wall, wall, wall, R"(type = "wall", velocity_m_s = [1.0, 0.0, 0.0])", symmetry, symmetry}).
inline std::string boundaries(const std::array<std::string, 6>& sides) {
  std::string table = "[fluid.boundaries]\n";
  for (std::size_t s = 0; s < 6; ++s) table += fmt::format("{} = {{ {} }}\n", side_names[s], sides[s]);
  return table;
}

/// Flow along x (inlet on x_min, outlet on x_max), symmetry planes across it.
inline std::string through_x(const std::string& inlet, const std::string& exit = outlet) {
  return boundaries({inlet, exit, symmetry, symmetry, symmetry, symmetry});
}

/// Flow up z (inlet on z_min, outlet on z_max), symmetry planes around it.
inline std::string through_z(const std::string& inlet, const std::string& exit = outlet) {
  return boundaries({symmetry, symmetry, symmetry, symmetry, inlet, exit});
}

/// The x and y sides given, symmetry planes in z (a pseudo-2-D block of one cell layer).
inline std::string planar(const std::string& x_min, const std::string& x_max, const std::string& y_min,
                          const std::string& y_max) {
  return boundaries({x_min, x_max, y_min, y_max, symmetry, symmetry});
}

/// Every side the same.
inline std::string all_sides(const std::string& side) { return boundaries({side, side, side, side, side, side}); }

/// [fluid.boundaries] of a one-dimensional periodic line along x (one cell across in y and z).
inline const std::string periodic_x_line_boundaries = boundaries({periodic, periodic, symmetry, symmetry, symmetry, symmetry});

/// [fluid.grid] of a box from the origin: its size [m] and cells per direction.
inline std::string grid(std::array<double, 3> size_m, std::array<int, 3> cells) {
  return fmt::format("[fluid.grid]\nsize_m = [{}, {}, {}]\ncells = [{}, {}, {}]\n", size_m[0], size_m[1], size_m[2], cells[0],
                     cells[1], cells[2]);
}

/// [fluid.gas] of humid air whose density and c_p are those at `reference_temperature_K`.
inline std::string humid_air_gas(double reference_temperature_K) {
  return fmt::format("[fluid.gas]\nmodel = \"humid_air\"\nreference_temperature_K = {}\n", reference_temperature_K);
}

/// A [[fluid.prescribed.region]] box between the corners [m] with the given keys (sources, porosity).
inline std::string region_box(std::array<double, 3> min_m, std::array<double, 3> max_m, const std::string& keys) {
  return fmt::format("[[fluid.prescribed.region]]\nshape = \"box\"\nmin_m = [{}, {}, {}]\nmax_m = [{}, {}, {}]\n{}", min_m[0],
                     min_m[1], min_m[2], max_m[0], max_m[1], max_m[2], keys);
}

/// [fluid.gas] of constant density [kg/m3] and viscosity [Pa s], other properties by default.
inline std::string constant_gas(double density, double viscosity) {
  return fmt::format("[fluid.gas]\nmodel = \"constant\"\ndensity_kg_m3 = {}\nviscosity_Pa_s = {}\n", density, viscosity);
}

/// [fluid] without the energy and vapour equations (flow only).
inline constexpr const char* flow_only = "[fluid]\nenergy = false\nvapour = false\n";

/// Lid-driven cavity: unit square, lid speed 1, density 1, viscosity 1/Re; pseudo-2-D (one z layer).
inline std::string cavity_scene(int n, double re, double courant, double time_step = 0.0) {
  return fmt::format(R"(
[fluid]
energy = false
vapour = false
[fluid.grid]
size_m = [1.0, 1.0, {h}]
cells = [{n}, {n}, 1]
[fluid.gas]
model = "constant"
density_kg_m3 = 1.0
viscosity_Pa_s = {mu}
[fluid.time]
courant = {co}
time_step_s = {dt}
max_courant = 5.0
[fluid.numerics]
pressure_tolerance = 1e-8
momentum_tolerance = 1e-6
momentum_scheme = "central"
{bc})",
                     fmt::arg("n", n), fmt::arg("h", 1.0 / n), fmt::arg("mu", 1.0 / re), fmt::arg("co", courant),
                     fmt::arg("dt", time_step),
                     fmt::arg("bc", planar(wall, wall, wall, R"(type = "wall", velocity_m_s = [1.0, 0.0, 0.0])")));
}

/// u on the face line x = 0.5 (faces i = n/2) at the cell-centre heights, with the wall values
/// u(0) = 0 and u(1) = lid, interpolated linearly to the heights ys.
inline std::vector<double> centreline_u(const FluidSolver& s, const std::vector<double>& ys, double lid = 1.0) {
  const auto& l = s.grid().layout();
  const int n = l.n[1];
  std::vector<double> y{0.0}, u{0.0};
  for (int j = 0; j < n; ++j) {
    y.push_back((j + 0.5) / n);
    u.push_back(s.state().u[0][static_cast<std::size_t>(l.at(l.n[0] / 2, j, 0))]);
  }
  y.push_back(1.0);
  u.push_back(lid);
  std::vector<double> out;
  for (const double yy : ys) {
    std::size_t a = 0;
    while (a + 2 < y.size() && y[a + 1] < yy) ++a;
    const double w = (yy - y[a]) / (y[a + 1] - y[a]);
    out.push_back(u[a] + w * (u[a + 1] - u[a]));
  }
  return out;
}

/// Runs in windows of `window` until the largest change of the centreline u over a window,
/// divided by the window, falls below `tol` (per unit time) or `max_time` passes. Returns the time.
inline double run_to_steady(FluidSolver& s, double window, double tol, double max_time) {
  std::vector<double> ys;
  for (int j = 0; j < 64; ++j) ys.push_back((j + 0.5) / 64.0);
  auto prev = centreline_u(s, ys);
  while (s.time() < max_time) {
    s.advance(s.time(), window);
    const auto now = centreline_u(s, ys);
    double change = 0.0;
    for (std::size_t i = 0; i < now.size(); ++i) change = std::max(change, std::abs(now[i] - prev[i]));
    prev = now;
    if (change / window < tol) break;
  }
  return s.time();
}

/// Ghia, Ghia & Shin (1982) Table I rows: y and u at Re 100, 400, 1000 (equations/ghia_1982_table1.txt).
struct GhiaRow {
  double y, re100, re400, re1000;
};
inline std::vector<GhiaRow> ghia_table() {
  const char* src = std::getenv("KILN_SOURCE_DIR");
  const std::filesystem::path path = std::filesystem::path(src ? src : ".") / "fluid/tests/equations/ghia_1982_table1.txt";
  std::ifstream in(path);
  std::vector<GhiaRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    GhiaRow r{};
    if (std::sscanf(line.c_str(), "%lf %lf %lf %lf", &r.y, &r.re100, &r.re400, &r.re1000) == 4) rows.push_back(r);
  }
  return rows;
}

}  // namespace kiln::fluid::testing
