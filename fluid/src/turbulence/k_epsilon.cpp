#include "turbulence/k_epsilon.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "equations/face_kinds.hpp"
#include "equations/limiters.hpp"
#include "equations/scalar_transport.hpp"
#include "grid/ghosts.hpp"
#include "grid/grid.hpp"
#include "turbulence/wall_functions.hpp"

namespace kiln::fluid {

namespace {

// Floors that keep k, epsilon and k/epsilon finite in a laminar region (inlet intensity 0): mu_t
// there is rho C_mu k^2/eps ~ 1e-13 rho, nothing next to any gas viscosity.
constexpr double k_floor_m2_s2 = 1e-12;
constexpr double eps_floor_m2_s3 = 1e-12;
// The wall functions use the standard C_mu for both variants (Fluent's realizable model does too).
constexpr double c_mu_standard = 0.09;

// epsilon of turbulence with kinetic energy k and length scale l: C_mu^3/4 k^3/2 / l.
double epsilon_from_length(double k, double l_m) {
  return std::max(std::pow(c_mu_standard, 0.75) * std::pow(k, 1.5) / l_m, eps_floor_m2_s3);
}
// k of turbulence of intensity I at speed U: 3/2 (I U)^2.
double k_from_intensity(double intensity, double speed) { return std::max(1.5 * intensity * intensity * speed * speed, k_floor_m2_s2); }

double norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Gas cells of the grid: f(padded index).
template <class F>
void for_each_gas_cell(const Grid& grid, F&& f) {
  for_each_cell(grid.layout(), [&](int, int, int, std::ptrdiff_t p) {
    if (!grid.is_solid(p)) f(static_cast<std::size_t>(p));
  });
}

// The realizable model's C_mu (Shih et al. 1995, eq. 11-13, 21-23) from the strain S_ij and rotation
// W_ij tensors of a cell.
double realizable_c_mu(const double (&S)[3][3], const double (&W)[3][3], double k, double eps) {
  double ss = 0.0, ww = 0.0, sss = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      ss += S[i][j] * S[i][j];
      ww += W[i][j] * W[i][j];
      for (int m = 0; m < 3; ++m) sss += S[i][j] * S[j][m] * S[m][i];
    }
  const double s_tilde = std::sqrt(ss);
  const double w = s_tilde > 0.0 ? sss / (s_tilde * s_tilde * s_tilde) : 0.0;
  const double phi = std::acos(std::clamp(std::sqrt(6.0) * w, -1.0, 1.0)) / 3.0;
  const double a_s = std::sqrt(6.0) * std::cos(phi);
  const double u_star = std::sqrt(ss + ww);
  return 1.0 / (4.04 + a_s * u_star * k / eps);
}

}  // namespace

KEpsilon::KEpsilon(const Params& p, Variant variant)
    : TurbulenceModel(p),
      variant_(variant),
      c_mu_(c_mu_standard),
      c1_(variant == Variant::standard ? 1.44 : 0.0),  // realizable: C_1 per cell
      c2_(variant == Variant::standard ? 1.92 : 1.9),
      sigma_k_(1.0),
      sigma_e_(variant == Variant::standard ? 1.3 : 1.2),
      intensity_(p.number_or("inlet_intensity", 0.05, Range::closed(0.0, 1.0))),
      length_scale_m_(p.number_or("inlet_length_scale_m", 0.0, Range::non_negative())),
      initial_k_(p.has("initial_k_m2_s2") ? p.number("initial_k_m2_s2", Range::positive()) : -1.0),
      initial_eps_(p.has("initial_epsilon_m2_s3") ? p.number("initial_epsilon_m2_s3", Range::positive()) : -1.0),
      max_ratio_(p.number_or("max_viscosity_ratio", 1e5, Range::positive())) {}

KEpsilon::~KEpsilon() = default;

void KEpsilon::attach(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter, const FlowState& state) {
  grid_ = &grid;
  bc_ = &boundaries;
  transport_ = std::make_unique<ScalarTransport>(grid, boundaries, limiter);
  const auto n = grid.layout().size;
  for (auto* v : {&k_, &eps_, &mu_t_, &gamma_, &source_, &sink_, &production_, &strain_, &source_e_, &sink_e_,
                  &wall_eps_, &wall_production_, &wall_count_})
    v->assign(n, 0.0);
  c_mu_cell_.assign(n, c_mu_);
  for (auto& u : uc_) u.assign(n, 0.0);
  if (length_scale_m_ <= 0.0) {
    const auto& l = grid.layout();
    length_scale_m_ = 0.07 * std::min({l.n[0] * grid.h()[0], l.n[1] * grid.h()[1], l.n[2] * grid.h()[2]});
  }
  find_walls(state);
  set_patch_values();
  // the initial fields: given, or the inlet turbulence at the largest inlet (or initial) speed
  double speed = 0.0;
  for (const auto& patch : boundaries.patches())
    if (patch.type == BoundaryType::inlet) speed = std::max(speed, norm(patch.velocity_m_s));
  for_each_gas_cell(grid, [&](std::size_t c) {
    const std::array<double, 3> u{state.u[0][c], state.u[1][c], state.u[2][c]};
    speed = std::max(speed, norm(u));
  });
  const double k0 = initial_k_ > 0.0 ? initial_k_ : k_from_intensity(intensity_, speed);
  const double e0 = initial_eps_ > 0.0 ? initial_eps_ : epsilon_from_length(k0, length_scale_m_);
  std::fill(k_.begin(), k_.end(), k0);
  std::fill(eps_.begin(), eps_.end(), e0);
  finish(state);
}

// The boundary faces of wall patches and the faces of solid cells next to gas: the wall cells.
void KEpsilon::find_walls(const FlowState& state) {
  const auto& l = grid_->layout();
  const auto& h = grid_->h();
  walls_.clear();
  for (int side = 0; side < 6; ++side) {
    const int d = side / 2;
    if (grid_->periodic(d)) continue;
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    std::array<int, 3> c{};
    c[d] = side % 2 == 0 ? 0 : l.n[d];
    for (c[e2] = 0; c[e2] < l.n[e2]; ++c[e2])
      for (c[e1] = 0; c[e1] < l.n[e1]; ++c[e1]) {
        const auto f = static_cast<std::size_t>(l.at(c[0], c[1], c[2]));
        if (state.face[static_cast<std::size_t>(d)][f] == FaceKind::blocked) continue;
        const auto cell = boundary_cell(side, c, *grid_);
        const auto& patch = bc_->at(side, cell[0], cell[1], cell[2]);
        if (patch.type != BoundaryType::wall) continue;
        walls_.push_back({static_cast<std::size_t>(l.at(cell[0], cell[1], cell[2])), d, 0.5 * h[d], patch.velocity_m_s});
      }
  }
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    for (int d = 0; d < 3; ++d) {
      const auto sd = static_cast<std::size_t>(l.stride[d]);
      for (const std::size_t nb : {c - sd, c + sd})
        if (grid_->is_solid(static_cast<std::ptrdiff_t>(nb))) walls_.push_back({c, d, 0.5 * h[d], {0.0, 0.0, 0.0}});
    }
  });
}

// Inlets: k = 3/2 (I |U|)^2, epsilon = C_mu^3/4 k^3/2 / l; other patches none (NaN).
void KEpsilon::set_patch_values() {
  const auto& patches = bc_->patches();
  patch_k_.assign(patches.size(), std::nan(""));
  patch_eps_.assign(patches.size(), std::nan(""));
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const auto& patch = patches[i];
    if (patch.type != BoundaryType::inlet) continue;
    double speed = norm(patch.velocity_m_s);
    for (const double v : patch.schedule_normal_velocity_m_s) speed = std::max(speed, std::abs(v));
    patch_k_[i] = k_from_intensity(intensity_, speed);
    patch_eps_[i] = epsilon_from_length(patch_k_[i], length_scale_m_);
  }
}

void KEpsilon::add_eddy_viscosity(const FlowState&, std::vector<double>& mu_eff) const {
  for (std::size_t p = 0; p < mu_eff.size(); ++p) mu_eff[p] += mu_t_[p];
}

double KEpsilon::wall_speed(const WallFace& w) const {
  double s2 = 0.0;
  for (int a = 0; a < 3; ++a)
    if (a != w.normal) {
      const double du = uc_[static_cast<std::size_t>(a)][w.cell] - w.velocity_m_s[static_cast<std::size_t>(a)];
      s2 += du * du;
    }
  return std::sqrt(s2);
}

// mu_wall = mu_eff away from walls (never read there), the log law's value in wall cells.
void KEpsilon::set_wall_viscosity(const FlowState& state, std::array<std::vector<double>, 3>& mu_wall) const {
  for (auto& m : mu_wall) m = state.mu_eff;
  for (const auto& w : walls_) {
    const auto c = w.cell;
    mu_wall[static_cast<std::size_t>(w.normal)][c] =
        wall_functions::log_law_cell(state.rho[c], state.mu[c], k_[c], w.y_m, 0.0, c_mu_standard).mu_wall_Pa_s;
  }
  for (auto& m : mu_wall) fill_ghosts(grid_->layout(), bc_->periodic_directions(), m, GhostRule::copy_nearest);
}

// Cell-centred velocities, then per gas cell the strain rate S = sqrt(2 S_ij S_ij) and (realizable)
// C_mu. Gradients across a cell by central differences of the cell-centred velocities, along the
// velocity's own direction from its two faces; none across a single non-periodic layer.
void KEpsilon::velocity_gradients(const FlowState& state) {
  const auto& l = grid_->layout();
  const auto& h = grid_->h();
  const auto periodic = bc_->periodic_directions();
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(l.stride[d]);
    auto& uc = uc_[static_cast<std::size_t>(d)];
    const auto& u = state.u[static_cast<std::size_t>(d)];
    for_each_gas_cell(*grid_, [&](std::size_t c) { uc[c] = 0.5 * (u[c] + u[c + sd]); });
    fill_ghosts(l, periodic, uc, GhostRule::copy_nearest);
  }
  const bool realizable = variant_ == Variant::realizable;
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    double G[3][3];  // G[a][b] = du_a/dx_b
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const auto sb = static_cast<std::size_t>(l.stride[b]);
        const auto ua = static_cast<std::size_t>(a);
        if (a == b) G[a][b] = (state.u[ua][c + sb] - state.u[ua][c]) / h[b];
        else if (l.n[b] == 1 && !periodic[b]) G[a][b] = 0.0;
        else G[a][b] = (uc_[ua][c + sb] - uc_[ua][c - sb]) / (2.0 * h[b]);
      }
    double S[3][3], W[3][3], ss = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        S[a][b] = 0.5 * (G[a][b] + G[b][a]);
        W[a][b] = 0.5 * (G[a][b] - G[b][a]);
        ss += S[a][b] * S[a][b];
      }
    strain_[c] = std::sqrt(2.0 * ss);
    if (realizable) c_mu_cell_[c] = realizable_c_mu(S, W, k_[c], eps_[c]);
  });
}

// The wall cells' production and epsilon, averaged over the walls a cell touches.
void KEpsilon::wall_cells(const FlowState& state) {
  for (const auto& w : walls_) {
    wall_eps_[w.cell] = 0.0;
    wall_production_[w.cell] = 0.0;
    wall_count_[w.cell] = 0.0;
  }
  for (const auto& w : walls_) {
    const auto c = w.cell;
    const auto cell = wall_functions::log_law_cell(state.rho[c], state.mu[c], k_[c], w.y_m, wall_speed(w), c_mu_standard);
    wall_eps_[c] += cell.epsilon_m2_s3;
    wall_production_[c] += cell.production_W_m3;
    wall_count_[c] += 1.0;
  }
  for (const auto& w : walls_) {
    const auto c = w.cell;
    if (wall_count_[c] == 0.0) continue;
    production_[c] = wall_production_[c] / wall_count_[c];
    eps_[c] = std::max(wall_eps_[c] / wall_count_[c], eps_floor_m2_s3);
    wall_count_[c] = 0.0;  // done: the next faces of this cell find it set
  }
}

// Sources (explicit, >= 0) and implicit sinks of both equations, their diffusion coefficients later.
void KEpsilon::sources(const FlowState& state) {
  for_each_gas_cell(*grid_, [&](std::size_t c) { production_[c] = mu_t_[c] * strain_[c] * strain_[c]; });
  wall_cells(state);
  const bool realizable = variant_ == Variant::realizable;
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    const double eg = state.eps[c], rho = state.rho[c], k = k_[c], e = eps_[c];
    source_[c] = eg * production_[c];
    sink_[c] = eg * rho * e / k;
    if (realizable) {
      const double eta = strain_[c] * k / e;
      source_e_[c] = eg * rho * std::max(0.43, eta / (eta + 5.0)) * strain_[c] * e;
      sink_e_[c] = eg * rho * c2_ * e / (k + std::sqrt(state.mu[c] / rho * e));
    } else {
      source_e_[c] = eg * c1_ * e / k * production_[c];
      sink_e_[c] = eg * rho * c2_ * e / k;
    }
  });
}

void KEpsilon::advance(const FlowState& state, double dt_s) {
  const auto& l = grid_->layout();
  const auto periodic = bc_->periodic_directions();
  velocity_gradients(state);
  sources(state);
  const auto diffusion = [&](double sigma) {
    for_each_gas_cell(*grid_, [&](std::size_t c) { gamma_[c] = state.eps[c] * (state.mu[c] + mu_t_[c] / sigma); });
    fill_ghosts(l, periodic, gamma_, GhostRule::copy_nearest);
  };
  // epsilon's coefficients were taken from the old k and epsilon above; k first, then epsilon
  diffusion(sigma_k_);
  transport_->advance(state, {ScalarEquation::Quantity::other, &k_, &gamma_, &source_, 0.0, &patch_k_, &sink_}, dt_s);
  diffusion(sigma_e_);
  transport_->advance(state, {ScalarEquation::Quantity::other, &eps_, &gamma_, &source_e_, 0.0, &patch_eps_, &sink_e_},
                      dt_s);
  finish(state);
}

// Floors, the wall cells' epsilon from the new k, mu_t with its cap; a non-finite value stops the run.
void KEpsilon::finish(const FlowState& state) {
  const auto& l = grid_->layout();
  const auto periodic = bc_->periodic_directions();
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    if (!std::isfinite(k_[c]) || !std::isfinite(eps_[c]))
      throw std::runtime_error(fmt::format("k-epsilon: non-finite k = {} or epsilon = {} at padded cell {}", k_[c], eps_[c], c));
    k_[c] = std::max(k_[c], k_floor_m2_s2);
    eps_[c] = std::max(eps_[c], eps_floor_m2_s3);
  });
  wall_cells(state);  // epsilon of the wall cells from the new k (their production is not used again)
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    const double mu = state.mu[c] > 0.0 ? state.mu[c] : std::numeric_limits<double>::max() / max_ratio_;
    mu_t_[c] = std::min(state.rho[c] * c_mu_cell_[c] * k_[c] * k_[c] / eps_[c], max_ratio_ * mu);
  });
  for (auto* v : {&k_, &eps_, &mu_t_}) fill_ghosts(l, periodic, *v, GhostRule::copy_nearest);
}

TurbulenceFields KEpsilon::fields() {
  return {{"turbulence_k", &k_}, {"turbulence_epsilon", &eps_}, {"turbulence_mu_t", &mu_t_}, {"turbulence_c_mu", &c_mu_cell_}};
}

}  // namespace kiln::fluid
