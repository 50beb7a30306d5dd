#pragma once
// Fully developed turbulent channel flow between walls at y = 0 and y = 2 delta, periodic along x,
// driven by a body force G = rho g_x: at steady state the wall shear balances it exactly,
// tau_w = rho g_x delta, whatever the closure, so u_tau = sqrt(g_x delta) is fixed and the closure
// decides the bulk velocity. Units: delta = 1, rho = 1, u_tau = 1, nu = 1/Re_tau.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "support/cases.hpp"

namespace kiln::fluid::testing {

struct ChannelRun {
  std::vector<double> y_plus, u_plus;  // cell centres of the lower half
  double bulk_u_plus = 0.0;            // U_b / u_tau
  double min_k = 0.0, min_epsilon = 0.0;  // (omega for k-omega closures)
  bool finite = true;
};

/// The channel scene: ny cells across 2 delta, one (periodic) cell along x and z; `turbulence` the
/// body of [fluid.turbulence].
inline std::string turbulent_channel_scene(int ny, double re_tau, const std::string& turbulence, double dt_s) {
  return fmt::format(R"({flow}gravity_m_s2 = [1.0, 0.0, 0.0]
[fluid.initial]
velocity_m_s = [15.0, 0.0, 0.0]
{grid}{gas}[fluid.time]
time_step_s = {dt}
max_courant = 100.0
[fluid.numerics]
momentum_solver = "bicgstab"
momentum_tolerance = 1e-10
[fluid.turbulence]
{turbulence}
{bc})",
                     fmt::arg("flow", flow_only), fmt::arg("grid", grid({1.0, 2.0, 1.0}, {1, ny, 1})),
                     fmt::arg("gas", constant_gas(1.0, 1.0 / re_tau)), fmt::arg("dt", dt_s),
                     fmt::arg("turbulence", turbulence),
                     fmt::arg("bc", boundaries({periodic, periodic, wall, wall, periodic, periodic})));
}

inline ChannelRun run_turbulent_channel(int ny, double re_tau, const std::string& turbulence, double time_s,
                                        double dt_s = 0.05) {
  FluidSolver s(SceneFile::parse(turbulent_channel_scene(ny, re_tau, turbulence, dt_s)));
  s.advance(0.0, time_s);
  ChannelRun r;
  const auto f = s.gas_fields();
  const double h = 2.0 / ny;
  double sum = 0.0;
  for (int j = 0; j < ny; ++j) {
    const double u = f.gas_velocity()[3 * static_cast<std::size_t>(j)];
    r.finite = r.finite && std::isfinite(u);
    sum += u;
    if (j < ny / 2) {
      r.y_plus.push_back((j + 0.5) * h * re_tau);
      r.u_plus.push_back(u);
    }
  }
  r.bulk_u_plus = sum / ny;
  const auto saved = s.restart_state();
  const auto& k = saved.at("turbulence_k");
  const auto& e = saved.count("turbulence_epsilon") ? saved.at("turbulence_epsilon") : saved.at("turbulence_omega");
  const auto& l = s.grid().layout();
  r.min_k = r.min_epsilon = 1e300;
  for (int j = 0; j < ny; ++j) {
    const auto p = static_cast<std::size_t>(l.at(0, j, 0));
    r.finite = r.finite && std::isfinite(k[p]) && std::isfinite(e[p]);
    r.min_k = std::min(r.min_k, k[p]);
    r.min_epsilon = std::min(r.min_epsilon, e[p]);
  }
  return r;
}

/// The mean velocity of the DNS of Moser, Kim & Mansour, Phys. Fluids 11 (1999) 943, at Re_tau = 395
/// (chan395.means, https://turbulence.oden.utexas.edu/data/MKM/chan395/profiles/chan395.means, as
/// tabulated at these y+ in the reference-value audit of the rcfd project's docs): U+ at y+.
inline constexpr std::array<std::array<double, 2>, 6> mkm_395_u_plus{
    {{20.0, 12.007}, {30.0, 13.493}, {50.0, 14.856}, {100.0, 16.534}, {150.0, 17.646}, {300.0, 19.745}}};

/// MKM's U+ at y+ (20 <= y+ <= 300), linear in ln y+ between the tabulated points (the log layer is
/// straight there).
inline double mkm_395_at(double y_plus) {
  for (std::size_t i = 1; i < mkm_395_u_plus.size(); ++i) {
    const auto& a = mkm_395_u_plus[i - 1];
    const auto& b = mkm_395_u_plus[i];
    if (y_plus <= b[0]) return a[1] + (b[1] - a[1]) * std::log(y_plus / a[0]) / std::log(b[0] / a[0]);
  }
  return std::nan("");
}

/// Dean's correlation C_f = 0.073 Re_b^-1/4 (Dean, J. Fluids Eng. 100 (1978) 215, eq. 8), Re_b = U_b 2 delta/nu,
/// solved for U_b+ = sqrt(2/C_f) at a given Re_tau (C_f = 2/U_b+^2, Re_b = 2 Re_tau U_b+).
inline double dean_bulk_u_plus(double re_tau) {
  double ub = 17.0;
  for (int i = 0; i < 100; ++i) ub = std::sqrt(2.0 / (0.073 * std::pow(2.0 * re_tau * ub, -0.25)));
  return ub;
}

}  // namespace kiln::fluid::testing
