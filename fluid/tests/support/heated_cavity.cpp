#include "support/heated_cavity.hpp"

#include <cmath>

#include "kiln/properties/air.hpp"
#include "kiln/properties/humid_air.hpp"
#include "support/cases.hpp"

namespace kiln::fluid::testing {

namespace {

struct Cavity {
  double side_m, hot_K, cold_K, mean_K, diffusive_time_s;
};

Cavity size_for(double rayleigh, double epsilon, double T0) {
  const double p = 101325.0, g = 9.81;
  const double rho = humid_air::density(T0, p, 0.0);
  const double nu = air::viscosity(T0) / rho;
  const double alpha = air::conductivity(T0) / (rho * humid_air::heat_capacity(T0, 0.0));
  const double dT = 2.0 * epsilon * T0;
  const double L = std::cbrt(rayleigh * nu * alpha / (g * dT / T0));
  return {L, T0 * (1.0 + epsilon), T0 * (1.0 - epsilon), T0, L * L / alpha};
}

std::string scene_text(const Cavity& c, int n, const std::string& density, double T0) {
  return fmt::format(R"(
[fluid]
gravity_m_s2 = [0.0, -9.81, 0.0]
vapour = false
[fluid.initial]
temperature_K = {T0}
[fluid.gas]
model = "humid_air"
reference_temperature_K = {T0}
density = "{density}"
[fluid.numerics]
pressure_tolerance = 1e-10
{grid}{bc})",
                     fmt::arg("T0", T0), fmt::arg("density", density),
                     fmt::arg("grid", grid({c.side_m, c.side_m, c.side_m / n}, {n, n, 1})),
                     fmt::arg("bc", planar(fmt::format(R"(type = "wall", temperature_K = {})", c.hot_K),
                                           fmt::format(R"(type = "wall", temperature_K = {})", c.cold_K), wall, wall)));
}

// The mean wall heat flux q over k(T_0) dT / L: q is the discretisation's wall flux (the cell's
// conductivity, half a cell to the wall), which at steady state is the heat through every section.
// (The conductivity of air grows with T, so the hot wall's gradient is 0.8 % below the cold one's at
// epsilon = 0.005 for the same heat: the flux, not the gradient, is what both walls share.)
CavityNusselt nusselt(const FluidSolver& s, const Cavity& c, int n) {
  const auto& l = s.grid().layout();
  const auto& st = s.state();
  const double h = c.side_m / n, dT = c.hot_K - c.cold_K;
  CavityNusselt nu;
  for (int j = 0; j < n; ++j) {
    const auto hot = static_cast<std::size_t>(l.at(0, j, 0)), cold = static_cast<std::size_t>(l.at(n - 1, j, 0));
    nu.hot += st.conductivity[hot] * (c.hot_K - st.T[hot]) / (0.5 * h);
    nu.cold += st.conductivity[cold] * (st.T[cold] - c.cold_K) / (0.5 * h);
  }
  const double scale = c.side_m / (air::conductivity(c.mean_K) * dT * n);
  nu.hot *= scale;
  nu.cold *= scale;
  return nu;
}

}  // namespace

CavityNusselt heated_cavity_nusselt(double rayleigh, int n, const std::string& density, double epsilon,
                                    double mean_temperature_K, double max_diffusive_times) {
  const Cavity c = size_for(rayleigh, epsilon, mean_temperature_K);
  FluidSolver s(SceneFile::parse(scene_text(c, n, density, mean_temperature_K)));
  const double p0 = s.thermodynamic_pressure();
  const double window = 0.01 * c.diffusive_time_s;
  CavityNusselt last;
  int steps = 0;
  for (double t = 0.0; t < max_diffusive_times * c.diffusive_time_s; t += window) {
    steps += s.advance(t, window).steps;
    const CavityNusselt now = nusselt(s, c, n);
    const bool steady = std::abs(now.hot - last.hot) < 1e-4 * now.hot && std::abs(now.hot - now.cold) < 1e-3 * now.hot;
    last = now;
    if (steady) break;
  }
  last.steps = steps;
  last.thermodynamic_pressure_ratio = s.thermodynamic_pressure() / p0;
  return last;
}

}  // namespace kiln::fluid::testing
