#include "equations/momentum.hpp"

#include <algorithm>
#include <cmath>

#include "equations/limiters.hpp"
#include "grid/ghosts.hpp"

namespace kiln::fluid {

MomentumPredictor::MomentumPredictor(const Grid& grid, const Boundaries& boundaries, MomentumSettings settings)
    : grid_(grid), bc_(boundaries), settings_(settings) {
  system_.resize(grid.layout());
  em_.assign(grid.layout().size, 0.0);
}

void MomentumPredictor::assemble(int d, const FlowState& s, const std::vector<double>& u_old, double dt,
                                 const std::array<double, 3>& g, double rho_ref) {
  const auto& l = grid_.layout();
  const auto& h = grid_.h();
  const double V = grid_.cell_volume();
  const auto sd = static_cast<std::size_t>(l.stride[d]);
  const bool along = !(grid_.periodic(d) && l.n[d] == 1);
  const auto& u = s.u[d];
  const auto& kind = s.face[d];
  const MomentumScheme scheme = settings_.scheme;
  for_each_face(l, d, grid_.periodic(d), [&](const std::array<int, 3>& c, std::size_t f) {
        StencilRow& row = system_.rows[f];
        row = StencilRow{};
        if (kind[f] == FaceKind::outlet) {
          // zero gradient for outflow; backflow gets u* = 0 and only the pressure correction,
          // which keeps inflow through an outlet from feeding on itself (OpenFOAM's inletOutlet idea)
          const bool lo = c[d] == 0;
          const double inner = u[lo ? f + sd : f - sd];
          const bool outflow = lo ? inner < 0.0 : inner > 0.0;
          row.ap = 1.0;
          if (!outflow) return;
          row.a[static_cast<std::size_t>(2 * d + (lo ? 1 : 0))] = 1.0;
          // Zero gradient applies to the velocity without its pressure-gradient part (OpenFOAM's
          // HbyA): add back the inner face's tau dp/dx. The projection then puts the whole outlet
          // face gradient, (p_b - p_P)/(h/2), on this face. Without it the pressure of the last
          // cell equals the outlet's and the gradient there is half the bed's.
          const std::size_t P = lo ? f : f - sd;  // the boundary cell
          const double grad_inner = lo ? (s.p[P + sd] - s.p[P]) / h[d] : (s.p[P] - s.p[P - sd]) / h[d];
          row.b = face_pressure_response(s, f, sd, dt) * grad_inner;
          return;
        }
        if (kind[f] != FaceKind::unknown) return;
        const std::size_t L = f - sd;
        const std::size_t R = f;
        const double epsf = 0.5 * (s.eps[L] + s.eps[R]);
        const double rhof = 0.5 * (s.rho[L] + s.rho[R]);
        const double betaf = 0.5 * (s.beta[L] + s.beta[R]);
        const double inertia = rhof * epsf * V / dt;
        const double rho_g = s.rho_buoyancy.empty() ? rhof : 0.5 * (s.rho_buoyancy[L] + s.rho_buoyancy[R]);
        double ap = inertia + betaf * V;
        double b = inertia * u_old[f] - epsf * (s.p[R] - s.p[L]) / h[d] * V + epsf * (rho_g * g[d] - rho_ref * (grid_.periodic(d) ? 0.0 : g[d])) * V +
                   0.5 * (s.drag_explicit[d][L] + s.drag_explicit[d][R]) * V;
        const double uP = u[f];
        // the wall's diffusion coefficient over half a cell: mu_eff, or the wall function's mu_wall
        const auto wall_half = [&](int e, std::size_t Lc, std::size_t Rc, double laminar) {
          const auto& mw = s.mu_wall[static_cast<std::size_t>(e)];
          if (mw.empty()) return laminar;
          return 0.5 * (s.eps[Lc] * mw[Lc] + s.eps[Rc] * mw[Rc]) * grid_.face_area(e) / h[e];
        };
        auto link = [&](int slot, std::size_t nb, double F_out, double D) {
          const double a = D + std::max(-F_out, 0.0);
          row.a[static_cast<std::size_t>(slot)] = a;
          ap += a;
          if (scheme == MomentumScheme::upwind || kind[nb] == FaceKind::outlet) return;  // upwind next to outlets
          const double uN = u[nb];
          const double upwind = F_out > 0.0 ? uP : uN;
          double high = 0.5 * (uP + uN);
          if (scheme == MomentumScheme::limited) {
            // van Leer-limited face value from the upwind side; far-upwind node one further out
            const auto step = static_cast<std::ptrdiff_t>(nb) - static_cast<std::ptrdiff_t>(f);
            const auto far = static_cast<std::size_t>(F_out > 0.0 ? static_cast<std::ptrdiff_t>(f) - step
                                                                  : static_cast<std::ptrdiff_t>(nb) + step);
            const double uD = F_out > 0.0 ? uN : uP;
            const double jump = uD - upwind;
            high = upwind;
            if (jump != 0.0 && kind[far] != FaceKind::blocked) high += 0.5 * limiter_van_leer((upwind - u[far]) / jump) * jump;
          }
          b -= F_out * (high - upwind);
        };
        if (along) {
          const double A = grid_.face_area(d);
          link(2 * d + 1, f + sd, 0.5 * (s.flux[d][f] + s.flux[d][f + sd]), em_[R] * A / h[d]);
          link(2 * d, f - sd, -0.5 * (s.flux[d][f - sd] + s.flux[d][f]), em_[L] * A / h[d]);
        }
        for (int e = 0; e < 3; ++e) {
          if (e == d || (grid_.periodic(e) && l.n[e] == 1)) continue;
          const auto se = static_cast<std::size_t>(l.stride[e]);
          const double A = grid_.face_area(e);
          for (int side = 0; side < 2; ++side) {
            const double F_out = side == 1 ? 0.5 * (s.flux[e][L + se] + s.flux[e][R + se]) : -0.5 * (s.flux[e][L] + s.flux[e][R]);
            const std::size_t nb = side == 1 ? f + se : f - se;
            const int ce = c[e] + (side == 1 ? 1 : -1);
            const double D_half = 0.5 * (em_[L] + em_[R]) * A / h[e];
            if (!grid_.periodic(e) && (ce < 0 || ce >= l.n[e])) {
              const BoundaryPatch* uni = bc_.uniform(2 * e + side);
              if (uni && (uni->type == BoundaryType::symmetry || uni->type == BoundaryType::outlet)) continue;
              std::array<int, 3> cell = c;
              if (c[d] == l.n[d]) cell[d] -= 1;
              const auto& patch = uni ? *uni : bc_.at(2 * e + side, cell[0], cell[1], cell[2]);
              double coef = 0.0;
              if (patch.type == BoundaryType::wall) coef = 2.0 * wall_half(e, L, R, D_half);
              else if (patch.type == BoundaryType::inlet) coef = 2.0 * D_half + std::max(-F_out, 0.0);
              ap += coef;
              b += coef * patch.velocity_m_s[d];
            } else if (kind[nb] == FaceKind::blocked) {
              ap += 2.0 * wall_half(e, L, R, D_half);  // no-slip on the face of a solid cell, half a cell away
            } else {
              const std::size_t Ln = side == 1 ? L + se : L - se;
              const std::size_t Rn = side == 1 ? R + se : R - se;
              const double D = 0.25 * (em_[L] + em_[R] + em_[Ln] + em_[Rn]) * A / h[e];
              link(2 * e + side, nb, F_out, D);
            }
          }
        }
        row.ap = ap;
        row.b = b;
  });
}

// The solvers sweep faces 0 .. n-1 of each row; an outlet on the upper side (face n) has its row
// assembled but not visited, so it is applied here from the solved inner face.
void MomentumPredictor::set_upper_outlet_faces(int d, const std::vector<FaceKind>& kind, std::vector<double>& u) const {
  const auto& l = grid_.layout();
  if (grid_.periodic(d)) return;
  const auto sd = static_cast<std::size_t>(l.stride[d]);
  const auto slot = static_cast<std::size_t>(2 * d);
  const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
  std::array<int, 3> c{};
  c[d] = l.n[d];
  for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
    for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1]) {
      const auto f = static_cast<std::size_t>(l.at(c[0], c[1], c[2]));
      const StencilRow& row = system_.rows[f];
      if (row.ap != 0.0 && kind[f] == FaceKind::outlet) u[f] = (row.b + row.a[slot] * u[f - sd]) / row.ap;
    }
}

SolveReport MomentumPredictor::predict(FlowState& s, const std::array<std::vector<double>, 3>& u_old, double dt,
                                       const std::array<double, 3>& gravity, double rho_ref) {
  const auto& l = grid_.layout();
  const std::array<bool, 3> periodic{grid_.periodic(0), grid_.periodic(1), grid_.periodic(2)};
  const auto planes = active_planes(l);
  for (std::size_t p = planes.begin; p < planes.end; ++p) em_[p] = s.eps[p] * s.mu_eff[p];
  fill_ghosts(l, periodic, em_, GhostRule::copy_nearest);
  double scale = 1e-30;
  for (int d = 0; d < 3; ++d)
    for (const double v : s.u[d]) scale = std::max(scale, std::abs(v));
  SolveReport worst;
  worst.converged = true;
  for (int d = 0; d < 3; ++d) {
    if (l.n[d] == 1 && !grid_.periodic(d) &&
        std::find(s.face[d].begin(), s.face[d].end(), FaceKind::outlet) == s.face[d].end())
      continue;  // both faces are prescribed boundaries: nothing to solve
    assemble(d, s, u_old[d], dt, gravity, rho_ref);
    const SolveReport r = settings_.krylov
                              ? solve_bicgstab(system_, s.u[d], periodic, settings_.tolerance, settings_.max_iterations)
                              : solve_gauss_seidel(system_, s.u[d], periodic, settings_.tolerance * scale,
                                                   settings_.max_iterations);
    set_upper_outlet_faces(d, s.face[d], s.u[d]);
    worst.iterations = std::max(worst.iterations, r.iterations);
    // Gauss-Seidel's measure is the last sweep's largest change (m/s): relative to the velocity scale
    // (before or after the solve, so that a flow starting from rest does not divide by nothing), as
    // BiCGSTAB's relative residual is, so that one number says how far from converged a step stopped.
    double after = 0.0;
    for (const double v : s.u[d]) after = std::max(after, std::abs(v));
    const double rel = settings_.krylov || !std::isfinite(r.residual) ? r.residual : r.residual / std::max(scale, after);
    worst.residual = std::isfinite(rel) ? std::max(worst.residual, rel) : rel;
    worst.converged = worst.converged && r.converged;
    if (!std::isfinite(rel)) break;
  }
  return worst;
}

}  // namespace kiln::fluid
