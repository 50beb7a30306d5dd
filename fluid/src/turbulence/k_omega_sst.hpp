#pragma once
// Menter's shear-stress transport k-omega closure (Menter, AIAA J. 32 (1994) 1598; the 2003 form of
// Menter, Kuntz & Langtry, "Ten years of industrial experience with the SST turbulence model",
// Turbulence, Heat and Mass Transfer 4 (2003) 625, eq. 1-4 and the constants there), volume-averaged
// like the k-epsilon closures (eps_g in every term):
//
//   d(eps_g rho k)/dt + div(eps_g rho u k) = div(eps_g (mu + sigma_k mu_t) grad k) + eps_g (P~_k - beta* rho k omega)
//   d(eps_g rho w)/dt + div(eps_g rho u w) = div(eps_g (mu + sigma_w mu_t) grad w)
//        + eps_g (alpha rho S^2 - beta rho w^2 + 2 (1 - F1) rho sigma_w2 grad k . grad w / w)
//   mu_t = rho a1 k / max(a1 w, S F2),  P~_k = min(mu_t S^2, 10 beta* rho k w),  S = sqrt(2 S_ij S_ij)
//   F1 = tanh(min(max(sqrt(k)/(beta* w y), 500 nu/(y^2 w)), 4 rho sigma_w2 k/(CD y^2))^4)
//   F2 = tanh(max(2 sqrt(k)/(beta* w y), 500 nu/(y^2 w))^2),  CD = max(2 rho sigma_w2 grad k . grad w / w, 1e-10)
//   phi = F1 phi_1 + (1 - F1) phi_2 for alpha, beta, sigma_k, sigma_w: alpha_1 = 5/9, beta_1 = 3/40,
//   sigma_k1 = 0.85, sigma_w1 = 0.5, alpha_2 = 0.44, beta_2 = 0.0828, sigma_k2 = 1, sigma_w2 = 0.856,
//   beta* = 0.09, a1 = 0.31; y the distance to the nearest wall.
//
// Automatic near-wall treatment (Menter 2003, sec. "near-wall treatment"; Esch & Menter 2003): in a
// wall cell, u_tau = (u_vis^4 + u_log^4)^1/4 with u_vis = sqrt(nu U_P/y_p) and u_log from the log law
// U_P/u_log = ln(E y_p u_log/nu)/kappa, tau_w = rho u_tau^2, omega fixed at
// sqrt(omega_vis^2 + omega_log^2), omega_vis = 6 nu/(beta_1 y_p^2), omega_log = u_tau/(sqrt(beta*) kappa y_p),
// zero flux of k. The wall cell's production is kiln's blend of the log-law value tau_w u_tau/(kappa y_p)
// and the cell's own mu_t S^2 with the weight u_log^4/(u_vis^4 + u_log^4) of the log law in u_tau.
// The pieces that k-epsilon has (transport, positivity, inlet values, limits) are the same; the
// inlets bring omega = sqrt(k)/(C_mu^1/4 l).
#include <memory>

#include "turbulence/turbulence_model.hpp"
#include "turbulence/two_equation_support.hpp"

namespace kiln::fluid {

class ScalarTransport;

class KOmegaSST final : public TurbulenceModel {
 public:
  explicit KOmegaSST(const Params& p);
  ~KOmegaSST() override;
  KOmegaSST(const KOmegaSST&) = delete;
  KOmegaSST& operator=(const KOmegaSST&) = delete;

  void attach(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter, const FlowState& state) override;
  void add_eddy_viscosity(const FlowState& state, std::vector<double>& mu_eff) const override;
  void set_wall_viscosity(const FlowState& state, std::array<std::vector<double>, 3>& mu_wall) const override;
  void advance(const FlowState& state, double dt_s) override;
  TurbulenceFields fields() override;

 private:
  struct WallCell {
    double mu_wall, omega, production;
  };
  [[nodiscard]] WallCell wall_cell(const FlowState& state, const two_equation::WallFace& w, double speed) const;
  void gradients_and_blending(const FlowState& state);
  void sources(const FlowState& state);
  void fix_wall_cells(const FlowState& state, bool with_production);
  void finish(const FlowState& state);

  double intensity_, length_scale_m_, initial_k_, initial_omega_, max_ratio_;
  const Grid* grid_ = nullptr;
  const Boundaries* bc_ = nullptr;
  std::unique_ptr<ScalarTransport> transport_;
  std::vector<two_equation::WallFace> walls_;
  std::vector<double> k_, omega_, mu_t_;                                 // carried between steps
  std::vector<double> y_, f1_, f2_, strain_, cross_, production_;        // per step
  std::vector<double> gamma_, source_k_, sink_k_, source_w_, sink_w_;    // the equations' coefficients
  std::vector<double> wall_omega_, wall_production_, wall_count_;
  std::array<std::vector<double>, 3> uc_;
  std::vector<double> patch_k_, patch_omega_;
};

}  // namespace kiln::fluid
