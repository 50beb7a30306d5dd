#include "turbulence/k_omega_sst.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

#include "equations/limiters.hpp"
#include "equations/scalar_transport.hpp"
#include "grid/ghosts.hpp"
#include "grid/grid.hpp"
#include "turbulence/wall_functions.hpp"

namespace kiln::fluid {

namespace {

using namespace two_equation;

// Menter, Kuntz & Langtry (2003), the constants of eq. 1-4
constexpr double beta_star = 0.09, a1 = 0.31;
constexpr double alpha_1 = 5.0 / 9.0, beta_1 = 3.0 / 40.0, sigma_k1 = 0.85, sigma_w1 = 0.5;
constexpr double alpha_2 = 0.44, beta_2 = 0.0828, sigma_k2 = 1.0, sigma_w2 = 0.856;
constexpr double omega_floor_1_s = 1e-12;

double blend(double f1, double inner, double outer) { return f1 * inner + (1.0 - f1) * outer; }

// omega of turbulence with kinetic energy k and length scale l: sqrt(k)/(C_mu^1/4 l) (= epsilon/(beta* k)).
double omega_from_length(double k, double l_m) { return std::max(std::sqrt(k) / (std::pow(beta_star, 0.25) * l_m), omega_floor_1_s); }

// u_tau of the log law at the wall cell, U/u = ln(E y u/nu)/kappa, by fixed-point iteration from u0.
double log_law_u_tau(double speed, double y, double nu, double u0) {
  double u = std::max(u0, 1e-30);
  for (int i = 0; i < 20; ++i)
    u = wall_functions::kappa * speed / std::log(wall_functions::E * std::max(y * u / nu, 1.0));
  return u;
}

}  // namespace

KOmegaSST::KOmegaSST(const Params& p)
    : TurbulenceModel(p),
      intensity_(p.number_or("inlet_intensity", 0.05, Range::closed(0.0, 1.0))),
      length_scale_m_(p.number_or("inlet_length_scale_m", 0.0, Range::non_negative())),
      initial_k_(p.has("initial_k_m2_s2") ? p.number("initial_k_m2_s2", Range::positive()) : -1.0),
      initial_omega_(p.has("initial_omega_1_s") ? p.number("initial_omega_1_s", Range::positive()) : -1.0),
      max_ratio_(p.number_or("max_viscosity_ratio", 1e5, Range::positive())) {}

KOmegaSST::~KOmegaSST() = default;

void KOmegaSST::attach(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter, const FlowState& state) {
  grid_ = &grid;
  bc_ = &boundaries;
  transport_ = std::make_unique<ScalarTransport>(grid, boundaries, limiter);
  const auto n = grid.layout().size;
  for (auto* v : {&k_, &omega_, &mu_t_, &f1_, &f2_, &strain_, &cross_, &production_, &gamma_, &source_k_, &sink_k_,
                  &source_w_, &sink_w_, &wall_omega_, &wall_production_, &wall_count_})
    v->assign(n, 0.0);
  for (auto& u : uc_) u.assign(n, 0.0);
  if (length_scale_m_ <= 0.0) length_scale_m_ = default_length_scale_m(grid);
  walls_ = find_walls(grid, boundaries, state);
  y_ = wall_distance(grid, walls_);
  const auto& patches = boundaries.patches();
  patch_k_.assign(patches.size(), std::nan(""));
  patch_omega_.assign(patches.size(), std::nan(""));
  for (std::size_t i = 0; i < patches.size(); ++i)
    if (patches[i].type == BoundaryType::inlet) {
      patch_k_[i] = k_from_intensity(intensity_, inlet_speed(patches[i]));
      patch_omega_[i] = omega_from_length(patch_k_[i], length_scale_m_);
    }
  const double k0 = initial_k_ > 0.0 ? initial_k_ : k_from_intensity(intensity_, largest_speed(grid, boundaries, state));
  const double w0 = initial_omega_ > 0.0 ? initial_omega_ : omega_from_length(k0, length_scale_m_);
  std::fill(k_.begin(), k_.end(), k0);
  std::fill(omega_.begin(), omega_.end(), w0);
  finish(state);
}

void KOmegaSST::add_eddy_viscosity(const FlowState&, std::vector<double>& mu_eff) const {
  for (std::size_t p = 0; p < mu_eff.size(); ++p) mu_eff[p] += mu_t_[p];
}

// The automatic wall treatment of one wall face (see the header).
KOmegaSST::WallCell KOmegaSST::wall_cell(const FlowState& state, const WallFace& w, double speed) const {
  const auto c = w.cell;
  const double rho = state.rho[c], mu = state.mu[c], nu = mu / rho, y = w.y_m;
  const double u_vis = std::sqrt(nu * speed / y);
  const double u_log = log_law_u_tau(speed, y, nu, u_vis);
  const double v4 = std::pow(u_vis, 4), l4 = std::pow(u_log, 4);
  const double u_tau = std::pow(v4 + l4, 0.25);
  WallCell cell;
  const double tau_w = rho * u_tau * u_tau;
  cell.mu_wall = speed > 0.0 ? tau_w * y / speed : mu;
  const double omega_vis = 6.0 * nu / (beta_1 * y * y);
  const double omega_log = u_tau / (std::sqrt(beta_star) * wall_functions::kappa * y);
  cell.omega = std::sqrt(omega_vis * omega_vis + omega_log * omega_log);
  const double log_weight = v4 + l4 > 0.0 ? l4 / (v4 + l4) : 0.0;
  cell.production = log_weight * tau_w * u_tau / (wall_functions::kappa * y) + (1.0 - log_weight) * production_[c];
  return cell;
}

void KOmegaSST::set_wall_viscosity(const FlowState& state, std::array<std::vector<double>, 3>& mu_wall) const {
  for (auto& m : mu_wall) m = state.mu_eff;
  for (const auto& w : walls_) mu_wall[static_cast<std::size_t>(w.normal)][w.cell] = wall_cell(state, w, wall_speed(w, *grid_, state)).mu_wall;
  for (auto& m : mu_wall) fill_ghosts(grid_->layout(), bc_->periodic_directions(), m, GhostRule::copy_nearest);
}

// S, the cross-diffusion term 2 rho sigma_w2 grad k . grad w / w and the blending functions F1, F2.
void KOmegaSST::gradients_and_blending(const FlowState& state) {
  cell_velocity(*grid_, *bc_, state, uc_);
  const auto& l = grid_->layout();
  const auto& h = grid_->h();
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    double G[3][3];
    velocity_gradient(*grid_, state, uc_, c, G);
    double ss = 0.0, dk_dw = 0.0;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        const double s = 0.5 * (G[a][b] + G[b][a]);
        ss += s * s;
      }
      if (l.n[a] == 1 && !grid_->periodic(a)) continue;
      const auto sa = static_cast<std::size_t>(l.stride[a]);
      dk_dw += (k_[c + sa] - k_[c - sa]) * (omega_[c + sa] - omega_[c - sa]) / (4.0 * h[a] * h[a]);
    }
    strain_[c] = std::sqrt(2.0 * ss);
    const double rho = state.rho[c], nu = state.mu[c] / rho, k = k_[c], w = omega_[c], y = y_[c];
    cross_[c] = 2.0 * rho * sigma_w2 * dk_dw / w;
    const double cd = std::max(cross_[c], 1e-10);
    const double viscous = 500.0 * nu / (y * y * w);
    const double arg1 = std::min(std::max(std::sqrt(k) / (beta_star * w * y), viscous), 4.0 * rho * sigma_w2 * k / (cd * y * y));
    f1_[c] = std::tanh(std::pow(arg1, 4));
    const double arg2 = std::max(2.0 * std::sqrt(k) / (beta_star * w * y), viscous);
    f2_[c] = std::tanh(arg2 * arg2);
  });
}

// The wall cells' omega (and production), averaged over the walls a cell touches.
void KOmegaSST::fix_wall_cells(const FlowState& state, bool with_production) {
  for (const auto& w : walls_) wall_omega_[w.cell] = wall_production_[w.cell] = wall_count_[w.cell] = 0.0;
  for (const auto& w : walls_) {
    const auto cell = wall_cell(state, w, wall_speed(w, *grid_, state));
    wall_omega_[w.cell] += cell.omega;
    wall_production_[w.cell] += cell.production;
    wall_count_[w.cell] += 1.0;
  }
  for (const auto& w : walls_) {
    const auto c = w.cell;
    if (wall_count_[c] == 0.0) continue;
    if (with_production) production_[c] = wall_production_[c] / wall_count_[c];
    omega_[c] = std::max(wall_omega_[c] / wall_count_[c], omega_floor_1_s);
    wall_count_[c] = 0.0;
  }
}

void KOmegaSST::sources(const FlowState& state) {
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    production_[c] = std::min(mu_t_[c] * strain_[c] * strain_[c], 10.0 * beta_star * state.rho[c] * k_[c] * omega_[c]);
  });
  fix_wall_cells(state, true);
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    const double eg = state.eps[c], rho = state.rho[c], w = omega_[c], f1 = f1_[c];
    source_k_[c] = eg * production_[c];
    sink_k_[c] = eg * beta_star * rho * w;
    const double cross = (1.0 - f1) * cross_[c];  // 2 (1 - F1) rho sigma_w2 grad k . grad w / w
    source_w_[c] = eg * (blend(f1, alpha_1, alpha_2) * rho * strain_[c] * strain_[c] + std::max(cross, 0.0));
    sink_w_[c] = eg * (blend(f1, beta_1, beta_2) * rho * w + std::max(-cross, 0.0) / w);
  });
}

void KOmegaSST::advance(const FlowState& state, double dt_s) {
  const auto& l = grid_->layout();
  const auto periodic = bc_->periodic_directions();
  gradients_and_blending(state);
  sources(state);
  const auto diffusion = [&](double inner, double outer) {
    for_each_gas_cell(*grid_, [&](std::size_t c) {
      gamma_[c] = state.eps[c] * (state.mu[c] + blend(f1_[c], inner, outer) * mu_t_[c]);
    });
    fill_ghosts(l, periodic, gamma_, GhostRule::copy_nearest);
  };
  diffusion(sigma_k1, sigma_k2);
  transport_->advance(state, {ScalarEquation::Quantity::other, &k_, &gamma_, &source_k_, 0.0, &patch_k_, &sink_k_}, dt_s);
  diffusion(sigma_w1, sigma_w2);
  transport_->advance(state, {ScalarEquation::Quantity::other, &omega_, &gamma_, &source_w_, 0.0, &patch_omega_, &sink_w_},
                      dt_s);
  finish(state);
}

// Floors, the wall cells' omega, mu_t = rho a1 k / max(a1 w, S F2) with its cap; a non-finite value stops the run.
void KOmegaSST::finish(const FlowState& state) {
  const auto& l = grid_->layout();
  const auto periodic = bc_->periodic_directions();
  check_and_floor(*grid_, k_, omega_, omega_floor_1_s, "omega");
  if (state.mu[walls_.empty() ? 0 : walls_.front().cell] > 0.0) fix_wall_cells(state, false);
  for_each_gas_cell(*grid_, [&](std::size_t c) {
    const double mu = state.mu[c] > 0.0 ? state.mu[c] : std::numeric_limits<double>::max() / max_ratio_;
    mu_t_[c] = std::min(state.rho[c] * a1 * k_[c] / std::max(a1 * omega_[c], strain_[c] * f2_[c]), max_ratio_ * mu);
  });
  for (auto* v : {&k_, &omega_, &mu_t_}) fill_ghosts(l, periodic, *v, GhostRule::copy_nearest);
}

TurbulenceFields KOmegaSST::fields() {
  return {{"turbulence_k", &k_}, {"turbulence_omega", &omega_}, {"turbulence_mu_t", &mu_t_}};
}

}  // namespace kiln::fluid
