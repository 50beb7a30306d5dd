#include "equations/scalar_transport.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "equations/face_kinds.hpp"
#include "grid/ghosts.hpp"

namespace kiln::fluid {

ScalarTransport::ScalarTransport(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter)
    : grid_(grid), bc_(boundaries), limiter_(limiter) {
  const auto n = grid.layout().size;
  for (auto& g : G_) g.assign(n, 0.0);
  for (auto* v : {&q0_, &q1_, &phi1_, &rate_, &m_old_, &m_new_}) v->assign(n, 0.0);
}

namespace {

inline double harmonic(double a, double b) { return a + b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

// Dirichlet value of the scalar on a boundary patch, or NaN when the patch holds none.
double patch_value(const BoundaryPatch& p, const ScalarEquation& eq, const Boundaries& bc) {
  if (eq.quantity == ScalarEquation::Quantity::temperature)
    return p.temperature_K ? *p.temperature_K - eq.offset : std::nan("");
  if (eq.quantity == ScalarEquation::Quantity::other)
    return (*eq.patch_values)[static_cast<std::size_t>(&p - bc.patches().data())];
  return (p.type == BoundaryType::inlet || p.type == BoundaryType::outlet) ? p.vapour_mass_fraction : std::nan("");
}

// Calls f(padded index) for every interior cell that holds gas.
template <class F>
void for_each_gas_cell(const Grid& grid, F&& f) {
  for_each_cell(grid.layout(), [&](int, int, int, std::ptrdiff_t p) {
    if (!grid.is_solid(p)) f(static_cast<std::size_t>(p));
  });
}

}  // namespace

void ScalarTransport::fluxes(const FlowState& s, const ScalarEquation& eq, const std::vector<double>& phi,
                             double weight, ScalarLedger& ledger) {
  const auto& l = grid_.layout();
  const auto& h = grid_.h();
  const auto& gamma = *eq.gamma;
  const auto psi = limiter_.psi;
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    const double A = grid_.face_area(d);
    const bool periodic = grid_.periodic(d);
    auto& G = G_[d];
    const auto& F = s.flux[d];
    for_each_face(l, d, periodic, [&](const std::array<int, 3>& c, std::size_t f) {
          if (!periodic && (c[d] == 0 || c[d] == l.n[d])) return;  // boundary faces below
          if (s.face[d][f] == FaceKind::blocked) {
            G[f] = 0.0;
            return;
          }
          const std::size_t L = f - sd;
          const std::size_t R = f;
          const double Ff = F[f];
          const std::size_t U = Ff >= 0.0 ? L : R;
          const std::size_t D = Ff >= 0.0 ? R : L;
          const std::size_t UU = Ff >= 0.0 ? L - sd : R + sd;
          double face = phi[U];
          const double jump = phi[D] - phi[U];
          if (jump != 0.0 && !grid_.is_solid(static_cast<std::ptrdiff_t>(UU)))
            face += 0.5 * psi((phi[U] - phi[UU]) / jump) * jump;
          G[f] = Ff * face - harmonic(gamma[L], gamma[R]) * A / h[d] * (phi[R] - phi[L]);
    });
    if (periodic) {
      fill_periodic(l, bc_.periodic_directions(), G);  // face n[d] is face 0
      continue;
    }
    // boundary faces: serial, they also feed the ledger
    for_each_boundary_face(l, d, [&](int side, const std::array<int, 3>& c, std::size_t f) {
      G[f] = 0.0;
      if (s.face[d][f] == FaceKind::blocked) return;
      const auto cell = boundary_cell(2 * d + side, c, grid_);
      const auto P = static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2]));
      const auto& patch = bc_.at(2 * d + side, cell[0], cell[1], cell[2]);
      const double inward = side == 0 ? 1.0 : -1.0;  // +d points into the domain on the min side
      const double Fin = inward * F[f];                 // mass flow into the domain
      double value = patch_value(patch, eq, bc_);
      if (eq.enthalpy && !std::isnan(value))
        value = (*eq.enthalpy)(value, patch.type == BoundaryType::wall ? s.Y[P] : patch.vapour_mass_fraction);
      double conv = 0.0;  // phi flow into the domain by convection
      if (Fin > 0.0) conv = Fin * (std::isnan(value) ? phi[P] : value);
      else conv = Fin * phi[P];
      double diff = 0.0;  // ... by diffusion (Dirichlet patches)
      const bool dirichlet = !std::isnan(value) && patch.type != BoundaryType::outlet;
      if (dirichlet) diff = gamma[P] * A / (0.5 * h[d]) * (value - phi[P]);
      G[f] = inward * (conv + diff);
      if (conv > 0.0) ledger.in += weight * conv;
      else ledger.out -= weight * conv;
      if (patch.type == BoundaryType::wall) ledger.wall += weight * diff;
      else ledger.in += weight * diff;
    });
  }
  // rates per cell
  const auto sx = static_cast<std::size_t>(l.stride[0]);
  const auto sy = static_cast<std::size_t>(l.stride[1]);
  const auto sz = static_cast<std::size_t>(l.stride[2]);
  const double V = grid_.cell_volume();
  const auto* src = eq.source;
  double source_total = 0.0;
#pragma omp parallel for collapse(2) reduction(+ : source_total) schedule(static) if (worth_threads(l))
  for (int k = 0; k < l.n[2]; ++k)
    for (int j = 0; j < l.n[1]; ++j) {
      const auto p0 = static_cast<std::size_t>(l.at(0, j, k));
      for (int i = 0; i < l.n[0]; ++i) {
        const std::size_t p = p0 + static_cast<std::size_t>(i);
        if (grid_.is_solid(static_cast<std::ptrdiff_t>(p))) {
          rate_[p] = 0.0;
          continue;
        }
        const double S = src ? (*src)[p] * V : 0.0;
        source_total += S;
        rate_[p] = G_[0][p] - G_[0][p + sx] + G_[1][p] - G_[1][p + sy] + G_[2][p] - G_[2][p + sz] + S;
      }
    }
  ledger.source += weight * source_total;
}

// phi <- phi / (1 + ds sink V / m): the implicit (backward Euler) step of the sink d(m phi)/dt = -sink V phi
// over a sub-step; returns the amount removed (phi units * kg).
template <class Mass>
double ScalarTransport::apply_sink(const std::vector<double>& sink, std::vector<double>& phi, double ds, Mass&& mass) {
  const double V = grid_.cell_volume();
  double removed = 0.0;
  for_each_gas_cell(grid_, [&](std::size_t p) {
    const double m = mass(p);
    const double kept = phi[p] / (1.0 + ds * sink[p] * V / m);
    removed += m * (phi[p] - kept);
    phi[p] = kept;
  });
  return removed;
}

ScalarLedger ScalarTransport::advance(const FlowState& s, const ScalarEquation& eq, double dt) {
  const auto& l = grid_.layout();
  const auto& h = grid_.h();
  const double V = grid_.cell_volume();
  const auto periodic = bc_.periodic_directions();
  auto& phi = *eq.phi;
  const auto& gamma = *eq.gamma;
  // stable sub-step
  double worst = 0.0;
  for_each_gas_cell(grid_, [&](std::size_t p) {
    m_old_[p] = (s.rho_old.empty() ? s.rho[p] : s.rho_old[p]) * s.eps_old[p] * V;  // variable density: rho_old
    m_new_[p] = s.rho[p] * s.eps[p] * V;
    double sum = 0.0;
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      const double D = 2.0 * gamma[p] * grid_.face_area(d) / h[d];  // bounds harmonic means and half-cells
      sum += std::abs(s.flux[d][p]) + std::abs(s.flux[d][p + sd]) + 2.0 * D;
    }
    worst = std::max(worst, sum / std::min(m_old_[p], m_new_[p]));
  });
  ScalarLedger ledger;
  const int n = std::max(1, static_cast<int>(std::ceil(dt * worst / 0.9)));
  ledger.substeps = n;
  const double ds = dt / n;
  // the gas mass of a cell at the fraction w of the step (eps moves linearly over it)
  const auto mass_at = [&](std::size_t p, double w) { return m_old_[p] + w * (m_new_[p] - m_old_[p]); };
  for (int sub = 0; sub < n; ++sub) {
    const double wa = static_cast<double>(sub) / n;
    const double wb = static_cast<double>(sub + 1) / n;
    fill_ghosts(l, periodic, phi, GhostRule::copy_nearest);
    fluxes(s, eq, phi, 0.5 * ds, ledger);
    for_each_gas_cell(grid_, [&](std::size_t p) {
      q0_[p] = mass_at(p, wa) * phi[p];
      q1_[p] = q0_[p] + ds * rate_[p];
      phi1_[p] = q1_[p] / mass_at(p, wb);
    });
    fill_ghosts(l, periodic, phi1_, GhostRule::copy_nearest);
    fluxes(s, eq, phi1_, 0.5 * ds, ledger);
    for_each_gas_cell(grid_, [&](std::size_t p) {
      phi[p] = (0.5 * q0_[p] + 0.5 * (q1_[p] + ds * rate_[p])) / mass_at(p, wb);
    });
    if (eq.sink) ledger.source -= apply_sink(*eq.sink, phi, ds, [&](std::size_t p) { return mass_at(p, wb); });
  }
  fill_ghosts(l, periodic, phi, GhostRule::copy_nearest);
  return ledger;
}

}  // namespace kiln::fluid
