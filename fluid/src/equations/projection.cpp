#include "equations/projection.hpp"

#include <algorithm>
#include <cmath>

#include "equations/face_kinds.hpp"
#include "grid/ghosts.hpp"

namespace kiln::fluid {

namespace {
// -d(eps rho)/dt of a cell over the step [kg/(m^3 s)]: what continuity asks the net inflow to supply.
// A variable density (low-Mach, rho of the state at the step's end, rho_old at its start) adds the
// divergence of the density change to that of the volume fraction's (Najm, Wyckoff & Knio 1998,
// J. Comput. Phys. 143, eq. 14-16: the pressure equation takes the EOS density's rate of change).
inline double mass_change_rate(const FlowState& s, std::size_t p, double dt) {
  if (s.rho_old.empty()) return -s.rho[p] * (s.eps[p] - s.eps_old[p]) / dt;
  return -(s.rho[p] * s.eps[p] - s.rho_old[p] * s.eps_old[p]) / dt;
}
}  // namespace


void update_mass_fluxes(const Grid& grid, FlowState& s) {
  const auto& l = grid.layout();
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    const double A = grid.face_area(d);
    const bool periodic = grid.periodic(d);
    const int n = l.n[d];
    for_each_face(grid.layout(), d, periodic, [&](const std::array<int, 3>& c, std::size_t f) {
      if (s.face[d][f] == FaceKind::blocked) {
        s.flux[d][f] = 0.0;
        return;
      }
      // boundary faces take the porosity of their one cell and the density of the ghost cell beyond
      // (a copy of the cell's, but the inlet gas's with a variable density: FluidSolver's
      // set_inlet_densities)
      const bool lo = !periodic && c[d] == 0, hi = !periodic && c[d] == n;
      const std::size_t L = lo ? f : f - sd;
      const std::size_t R = hi ? f - sd : f;
      const std::size_t rho_L = hi ? f : f - sd;
      const std::size_t rho_R = lo ? f - sd : f;
      s.flux[d][f] = 0.25 * (s.rho[rho_L] + s.rho[rho_R]) * (s.eps[L] + s.eps[R]) * s.u[d][f] * A;
    });
    fill_periodic(l, {grid.periodic(0), grid.periodic(1), grid.periodic(2)}, s.flux[d]);
  }
}

void net_outflow(const Grid& grid, const FlowState& s, std::vector<double>& out) {
  const auto& l = grid.layout();
  const auto sx = static_cast<std::size_t>(l.stride[0]);
  const auto sy = static_cast<std::size_t>(l.stride[1]);
  const auto sz = static_cast<std::size_t>(l.stride[2]);
  for_each_row(l, [&](int, int, std::size_t p0) {
    for (int i = 0; i < l.n[0]; ++i) {
      const std::size_t p = p0 + static_cast<std::size_t>(i);
      out[p] = s.flux[0][p + sx] - s.flux[0][p] + s.flux[1][p + sy] - s.flux[1][p] + s.flux[2][p + sz] - s.flux[2][p];
    }
  });
}

Projection::Projection(const Grid& grid, const Boundaries& boundaries, MultigridSettings settings,
                       double reference_pressure_Pa)
    : grid_(grid), bc_(boundaries), solver_(grid.layout(), boundaries.periodic_directions(), settings),
      p_ref_(reference_pressure_Pa) {
  const auto& l = grid.layout();
  for (auto& t : tau_) t.assign(l.size, 0.0);
  rhs_.assign(l.size, 0.0);
  phi_.assign(l.size, 0.0);
  outlet_phi_.assign(l.size, 0.0);
}

SolveReport Projection::project(FlowState& s, double dt, const std::vector<double>* mass_source) {
  const auto& l = grid_.layout();
  const auto& h = grid_.h();
  const double V = grid_.cell_volume();
  auto& K = solver_.coefficients();
  update_mass_fluxes(grid_, s);  // F* from u*
  net_outflow(grid_, s, rhs_);
  for_each_cell(l, [&](int, int, int, std::ptrdiff_t pp) {
    const auto p = static_cast<std::size_t>(pp);
    double src = mass_change_rate(s, p, dt);
    if (mass_source) src += (*mass_source)[p];
    rhs_[p] = grid_.is_solid(pp) ? 0.0 : V * src - rhs_[p];
  });
  closed_ = true;
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    const double A = grid_.face_area(d);
    const auto planes = active_planes(l);
    std::fill(K[d].begin() + static_cast<std::ptrdiff_t>(planes.begin), K[d].begin() + static_cast<std::ptrdiff_t>(planes.end), 0.0);
    for_each_face(grid_.layout(), d, grid_.periodic(d), [&](const std::array<int, 3>& c, std::size_t f) {
      const auto kind = s.face[d][f];
      if (kind != FaceKind::unknown && kind != FaceKind::outlet) {
        tau_[d][f] = 0.0;
        return;
      }
      const double eps = 0.5 * (s.eps[f] + s.eps[f - sd]);
      const double rho = 0.5 * (s.rho[f] + s.rho[f - sd]);
      const double tau = face_pressure_response(s, f, sd, dt);
      tau_[d][f] = tau;
      if (kind == FaceKind::unknown) {
        K[d][f] = rho * eps * tau * A / h[d];
        return;
      }
      // outlet: Dirichlet half a cell away, phi_b = p_b - p_P
      const int side = 2 * d + (c[d] == 0 ? 0 : 1);
      const auto cell = boundary_cell(side, c, grid_);
      const auto P = static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2]));
      const double Kb = rho * eps * tau * A / (0.5 * h[d]);
      K[d][f] = Kb;
      // the outlet pressure holds at the height of the origin and varies hydrostatically (rho_ref g)
      // along the outlet, as the solved pressure does: a vertical outlet then drives no flow
      const double phib = bc_.at(side, cell[0], cell[1], cell[2]).pressure_Pa - p_ref_ - s.p[P];
      outlet_phi_[f] = phib;
#pragma omp atomic
      rhs_[P] += Kb * phib;
    });
  }
  for (int d = 0; d < 3 && closed_; ++d)
    closed_ = std::find(s.face[d].begin(), s.face[d].end(), FaceKind::outlet) == s.face[d].end();
  solver_.commit();
  {
    const auto planes = active_planes(l);
    std::fill(phi_.begin() + static_cast<std::ptrdiff_t>(planes.begin), phi_.begin() + static_cast<std::ptrdiff_t>(planes.end), 0.0);
  }
  const SolveReport rep = solver_.solve(rhs_, phi_);
  // correct velocities and pressure
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    for_each_face(grid_.layout(), d, grid_.periodic(d), [&](const std::array<int, 3>& c, std::size_t f) {
      const auto kind = s.face[d][f];
      if (kind == FaceKind::unknown) {
        s.u[d][f] -= tau_[d][f] * (phi_[f] - phi_[f - sd]) / h[d];
      } else if (kind == FaceKind::outlet) {
        const bool lo = c[d] == 0;
        const std::size_t P = lo ? f : f - sd;
        const double grad = lo ? (phi_[P] - outlet_phi_[f]) / (0.5 * h[d]) : (outlet_phi_[f] - phi_[P]) / (0.5 * h[d]);
        s.u[d][f] -= tau_[d][f] * grad;
      }
    });
    fill_periodic(l, bc_.periodic_directions(), s.u[d]);
  }
  for_each_cell(l, [&](int, int, int, std::ptrdiff_t p) { s.p[static_cast<std::size_t>(p)] += phi_[static_cast<std::size_t>(p)]; });
  fill_ghosts(l, bc_.periodic_directions(), s.p, GhostRule::copy_nearest);
  update_mass_fluxes(grid_, s);
  // continuity residual after the correction, relative to the cell's gas mass per step
  net_outflow(grid_, s, rhs_);
  double worst = 0.0;
  for_each_cell(l, [&](int, int, int, std::ptrdiff_t pp) {
    const auto p = static_cast<std::size_t>(pp);
    if (grid_.is_solid(pp)) return;
    double src = mass_change_rate(s, p, dt);
    if (mass_source) src += (*mass_source)[p];
    const double res = (V * src - rhs_[p]) * dt / (s.rho[p] * s.eps[p] * V);
    worst = std::max(worst, std::abs(res));
  });
  continuity_error_ = worst;
  return rep;
}

}  // namespace kiln::fluid
