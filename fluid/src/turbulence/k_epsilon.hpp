#pragma once
// Two-equation k-epsilon closures in volume-averaged form (the gas fraction eps_g in every term, as
// in the momentum equation, equations/momentum.hpp; zhou-2025-coke-silo-cfd-dem eq. 4-5):
//
//   d(eps_g rho k)/dt   + div(eps_g rho u k)   = div(eps_g (mu + mu_t/sigma_k) grad k) + eps_g (P_k - rho epsilon)
//   d(eps_g rho eps)/dt + div(eps_g rho u eps) = div(eps_g (mu + mu_t/sigma_e) grad eps) + eps_g S_eps
//   P_k = mu_t S^2,  S^2 = 2 S_ij S_ij,  S_ij = (du_i/dx_j + du_j/dx_i)/2,  mu_t = rho C_mu k^2/epsilon
//
// standard (Launder & Spalding, Comput. Methods Appl. Mech. Eng. 3 (1974) 269, eq. 2.4-2.7 and
// Table 2.1): S_eps = (C_1 P_k - C_2 rho epsilon) epsilon/k, C_mu = 0.09, C_1 = 1.44, C_2 = 1.92,
// sigma_k = 1.0, sigma_e = 1.3.
//
// realizable (Shih, Liou, Shabbir, Yang & Zhu, Computers & Fluids 24 (1995) 227, eq. 11-16, 21-23):
// S_eps = rho C_1 S epsilon - rho C_2 epsilon^2 / (k + sqrt(nu epsilon)), C_1 = max(0.43, eta/(eta+5)),
// eta = S k/epsilon, C_2 = 1.9, sigma_k = 1.0, sigma_e = 1.2, and a variable
// C_mu = 1/(A_0 + A_s U* k/epsilon), U* = sqrt(S_ij S_ij + W_ij W_ij) (W the rotation tensor),
// A_0 = 4.04 (Fluent's value; Shih et al. print 4.0), A_s = sqrt(6) cos(phi),
// phi = arccos(sqrt(6) W)/3, W = S_ij S_jk S_ki / (S_ij S_ij)^(3/2).
//
// Both are transported by equations/scalar_transport (explicit TVD, sub-cycled) with their
// dissipation as an implicit sink (k and epsilon stay positive for any time step) and the
// production as an explicit, non-negative source. Walls take the standard wall functions of
// turbulence/wall_functions.hpp (zero flux of k, epsilon fixed in the wall cell, P_k from the wall
// shear, the wall shear itself through FlowState::mu_wall); inlets take k = 3/2 (I |U|)^2 and
// epsilon = C_mu^3/4 k^3/2 / l (intensity I, length scale l); outlets zero gradient. mu_t is capped
// at max_viscosity_ratio * mu (Fluent's default limit 1e5). The 2/3 rho k div(u) part of P_k and
// particle source terms in k and epsilon are not included (the latter: docs/fluid.md).
#include <memory>

#include "turbulence/turbulence_model.hpp"
#include "turbulence/two_equation_support.hpp"

namespace kiln::fluid {

class ScalarTransport;

class KEpsilon : public TurbulenceModel {
 public:
  enum class Variant { standard, realizable };
  KEpsilon(const Params& p, Variant variant);
  ~KEpsilon() override;
  KEpsilon(const KEpsilon&) = delete;
  KEpsilon& operator=(const KEpsilon&) = delete;

  void attach(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter, const FlowState& state) override;
  void add_eddy_viscosity(const FlowState& state, std::vector<double>& mu_eff) const override;
  void set_wall_viscosity(const FlowState& state, std::array<std::vector<double>, 3>& mu_wall) const override;
  void advance(const FlowState& state, double dt_s) override;
  TurbulenceFields fields() override;

 private:
  void set_patch_values();
  void velocity_gradients(const FlowState& state);
  void sources(const FlowState& state);
  void wall_cells(const FlowState& state);
  void finish(const FlowState& state);

  Variant variant_;
  double c_mu_, c1_, c2_, sigma_k_, sigma_e_;
  double intensity_, length_scale_m_;  // inlet turbulence (length scale <= 0: 0.07 x shortest side)
  double initial_k_, initial_eps_;     // < 0: from the intensity and the largest inlet or initial speed
  double max_ratio_;
  const Grid* grid_ = nullptr;
  const Boundaries* bc_ = nullptr;
  std::unique_ptr<ScalarTransport> transport_;
  std::vector<two_equation::WallFace> walls_;
  std::vector<double> k_, eps_, mu_t_, c_mu_cell_;                // carried between steps
  std::vector<double> gamma_, source_, sink_, production_, strain_;  // work arrays of a step
  std::vector<double> source_e_, sink_e_, wall_eps_, wall_production_, wall_count_;
  std::array<std::vector<double>, 3> uc_;  // cell-centred velocity
  std::vector<double> patch_k_, patch_eps_;
};

class StandardKEpsilon final : public KEpsilon {
 public:
  explicit StandardKEpsilon(const Params& p) : KEpsilon(p, Variant::standard) {}
};

class RealizableKEpsilon final : public KEpsilon {
 public:
  explicit RealizableKEpsilon(const Params& p) : KEpsilon(p, Variant::realizable) {}
};

}  // namespace kiln::fluid
