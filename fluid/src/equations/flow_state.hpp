#pragma once
// Everything the gas-phase equations update, on the padded layout of the grid.
//
// Staggered (MAC) arrangement: u[d][P] is the interstitial gas velocity normal to the lower face of
// cell P in direction d, flux[d][P] the gas mass flow through it (rho eps u A, kg/s, positive
// along +d). Cell values: pressure p relative to the reference pressure, temperature, vapour mass
// fraction, gas volume fraction eps, and the gas properties per cell.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "grid/layout.hpp"

namespace kiln::fluid {

/// What a face of the staggered grid is for the momentum and pressure equations.
enum class FaceKind : std::uint8_t {
  unknown,  // interior face: its velocity is solved for
  fixed,    // wall, symmetry or inlet: its velocity is prescribed
  outlet,   // pressure outlet: velocity extrapolated, then corrected by the projection
  blocked,  // touches a solid cell (or lies outside the domain): no flow
};

struct FlowState {
  Layout layout;
  std::array<std::vector<double>, 3> u;
  std::array<std::vector<double>, 3> flux;
  std::array<std::vector<FaceKind>, 3> face;
  std::vector<double> p;            // Pa, relative to the reference pressure
  std::vector<double> T;            // K
  std::vector<double> Y;            // kg vapour / kg gas
  std::vector<double> eps;          // gas volume fraction at the end of the step
  std::vector<double> eps_old;      // ... at its start
  std::vector<double> rho;          // kg/m^3 (with a variable density: at the end of the step)
  std::vector<double> rho_old;      // ... at its start; empty when the density is constant
  std::vector<double> rho_buoyancy; // the buoyancy term's density (Boussinesq); empty: rho
  std::vector<double> mu;           // molecular viscosity, Pa s
  std::vector<double> mu_eff;       // molecular + turbulent, Pa s
  // wall functions (turbulence/wall_functions.hpp): mu_wall[d][P] is the viscosity that gives the
  // wall shear stress tau_w = mu_wall (u_P - u_wall) / (h_d / 2) on a wall normal to d of cell P;
  // empty without a wall-function closure (no-slip with the molecular + turbulent viscosity)
  std::array<std::vector<double>, 3> mu_wall;
  std::vector<double> conductivity; // W/(m K)
  std::vector<double> diffusivity;  // vapour in gas, m^2/s
  // interphase sources per cell (gas side), window averages from the particles or prescribed
  std::vector<double> beta;                          // drag coefficient, kg/(m^3 s)
  std::array<std::vector<double>, 3> drag_explicit;  // N/m^3
  std::vector<double> heat_source;                   // W/m^3
  std::vector<double> vapour_source;                 // kg/(m^3 s)
  std::vector<double> vapour_enthalpy_source;        // W/m^3

  void resize(const Layout& l) {
    layout = l;
    for (int d = 0; d < 3; ++d) {
      u[d].assign(l.size, 0.0);
      flux[d].assign(l.size, 0.0);
      face[d].assign(l.size, FaceKind::blocked);
      drag_explicit[d].assign(l.size, 0.0);
    }
    for (auto* v : {&p, &T, &Y, &eps, &eps_old, &rho, &mu, &mu_eff, &conductivity, &diffusivity, &beta,
                    &heat_source, &vapour_source, &vapour_enthalpy_source})
      v->assign(l.size, 0.0);
    std::fill(eps.begin(), eps.end(), 1.0);
    std::fill(eps_old.begin(), eps_old.end(), 1.0);
  }
};

/// Velocity change per unit pressure gradient on a face (m3 s/kg) with the drag treated implicitly:
/// tau = eps / (rho eps / dt + beta), from face averages of cells f - sd and f. The projection
/// corrects with it and the outlet's zero-gradient row adds the inner face's share back with it;
/// the two must agree for the outlet pressure to sit on the face.
inline double face_pressure_response(const FlowState& s, std::size_t f, std::size_t sd, double dt) {
  const double eps = 0.5 * (s.eps[f] + s.eps[f - sd]);
  const double rho = 0.5 * (s.rho[f] + s.rho[f - sd]);
  const double beta = 0.5 * (s.beta[f] + s.beta[f - sd]);
  return eps / (rho * eps / dt + beta);
}

}  // namespace kiln::fluid
