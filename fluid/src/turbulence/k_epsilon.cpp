#include "turbulence/k_epsilon.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "equations/limiters.hpp"
#include "equations/scalar_transport.hpp"
#include "grid/ghosts.hpp"
#include "grid/grid.hpp"
#include "turbulence/two_equation_support.hpp"
#include "turbulence/wall_functions.hpp"

namespace kiln::fluid {

namespace {

using namespace two_equation;

// An epsilon floor that keeps k/epsilon finite in a laminar region: mu_t there is rho C_mu k^2/eps
// ~ 1e-13 rho, nothing next to any gas viscosity.
constexpr double eps_floor_m2_s3 = 1e-12;
// The wall functions use the standard C_mu for both variants (Fluent's realizable model does too).
constexpr double c_mu_standard = 0.09;

// epsilon of turbulence with kinetic energy k and length scale l: C_mu^3/4 k^3/2 / l.
double epsilon_from_length(double k, double l_m) {
  return std::max(std::pow(c_mu_standard, 0.75) * std::pow(k, 1.5) / l_m, eps_floor_m2_s3);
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
  if (length_scale_m_ <= 0.0) length_scale_m_ = default_length_scale_m(grid);
  walls_ = find_walls(grid, boundaries, state);
  set_patch_values();
  // the initial fields: given, or the inlet turbulence at the largest inlet (or initial) speed
  const double k0 = initial_k_ > 0.0 ? initial_k_ : k_from_intensity(intensity_, largest_speed(grid, boundaries, state));
  const double e0 = initial_eps_ > 0.0 ? initial_eps_ : epsilon_from_length(k0, length_scale_m_);
  std::fill(k_.begin(), k_.end(), k0);
  std::fill(eps_.begin(), eps_.end(), e0);
  finish(state);
}

// Inlets: k = 3/2 (I |U|)^2, epsilon = C_mu^3/4 k^3/2 / l; other patches none (NaN).
void KEpsilon::set_patch_values() {
  const auto& patches = bc_->patches();
  patch_k_.assign(patches.size(), std::nan(""));
  patch_eps_.assign(patches.size(), std::nan(""));
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const auto& patch = patches[i];
    if (patch.type != BoundaryType::inlet) continue;
    patch_k_[i] = k_from_intensity(intensity_, inlet_speed(patch));
    patch_eps_[i] = epsilon_from_length(patch_k_[i], length_scale_m_);
  }
}

void KEpsilon::add_eddy_viscosity(const FlowState&, std::vector<double>& mu_eff) const {
  for (std::size_t p = 0; p < mu_eff.size(); ++p) mu_eff[p] += mu_t_[p];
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

// Per gas cell the strain rate S = sqrt(2 S_ij S_ij) and (realizable) C_mu.
void KEpsilon::velocity_gradients(const FlowState& state) {
  cell_velocity(*grid_, *bc_, state, uc_);
  const bool realizable = variant_ == Variant::realizable;
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    double G[3][3];
    velocity_gradient(*grid_, state, uc_, c, G);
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
    const auto cell = wall_functions::log_law_cell(state.rho[c], state.mu[c], k_[c], w.y_m, wall_speed(w, *grid_, state), c_mu_standard);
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
  check_and_floor(*grid_, k_, eps_, eps_floor_m2_s3, "epsilon");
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
