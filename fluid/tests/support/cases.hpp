#pragma once
// Scene texts and helpers shared by the fluid tests.
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "solver/fluid_solver.hpp"

namespace kiln::fluid::testing {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// [fluid.boundaries] of a one-dimensional periodic line along x (one cell across in y and z).
inline constexpr const char* periodic_x_line_boundaries = R"([fluid.boundaries]
x_min = { type = "periodic" }
x_max = { type = "periodic" }
y_min = { type = "symmetry" }
y_max = { type = "symmetry" }
z_min = { type = "symmetry" }
z_max = { type = "symmetry" }
)";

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
[fluid.boundaries]
x_min = {{ type = "wall" }}
x_max = {{ type = "wall" }}
y_min = {{ type = "wall" }}
y_max = {{ type = "wall", velocity_m_s = [1.0, 0.0, 0.0] }}
z_min = {{ type = "symmetry" }}
z_max = {{ type = "symmetry" }}
)",
                     fmt::arg("n", n), fmt::arg("h", 1.0 / n), fmt::arg("mu", 1.0 / re), fmt::arg("co", courant),
                     fmt::arg("dt", time_step));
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
