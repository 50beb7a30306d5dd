#pragma once
// Pressure projection (incremental, Chorin-type with the drag in the time scale). From the
// corrected momentum equation rho eps (u - u*)/dt + beta (u - u*) = -eps grad(phi) the face
// velocity is u = u* - tau grad(phi), tau = eps / (rho eps/dt + beta), and the gas continuity
//   d(rho eps)/dt + div(rho eps u) = S_m           (zhou-2025 eq. 1; Li-Mason eq. 33)
// gives sum_f K_f (phi_P - phi_nb) = V (S_m - rho d(eps)/dt) - sum_out F*, K_f = rho eps tau A/h.
// With a variable density (state.rho_old not empty: low-Mach ideal gas) the source is
// V (S_m - ((rho eps)^{n+1} - (rho eps)^n)/dt): the velocity divergence the density change of the
// step asks for (the low-Mach divergence constraint, Majda & Sethian 1985; its discrete form in
// a projection as in Najm, Wyckoff & Knio 1998, J. Comput. Phys. 143, 381-402), so that the face
// fluxes satisfy the discrete continuity the scalar equations need to stay bounded.
// Pressure outlets are Dirichlet faces half a cell away with phi_b = p_b - p_P, so the pressure
// settles to the prescribed value there. Then p += phi and the face mass fluxes are refreshed.
#include <array>
#include <vector>

#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "grid/grid.hpp"
#include "linear_solvers/multigrid.hpp"

namespace kiln::fluid {

class Projection {
 public:
  /// The solved pressure is relative to reference_pressure_Pa and to the hydrostatic column
  /// rho_ref g.(x - origin) (see MomentumPredictor::predict); outlet pressures (absolute) are taken
  /// as the value at the origin's height, hydrostatic along the outlet.
  Projection(const Grid& grid, const Boundaries& boundaries, MultigridSettings settings, double reference_pressure_Pa);
  /// `mass_source` is S_m per cell [kg/(m^3 s)] or empty. Returns the pressure solver report.
  SolveReport project(FlowState& state, double dt, const std::vector<double>* mass_source);
  [[nodiscard]] bool closed() const { return closed_; }
  /// Largest |continuity residual| * dt / cell gas mass after the last projection.
  [[nodiscard]] double continuity_error() const { return continuity_error_; }

 private:
  const Grid& grid_;
  const Boundaries& bc_;
  PressureSolver solver_;
  double p_ref_;
  bool closed_ = true;
  double continuity_error_ = 0.0;
  std::array<std::vector<double>, 3> tau_;
  std::vector<double> rhs_, phi_, outlet_phi_;
};

/// Recomputes state.flux from state.u (rho eps u A on every face, 0 on blocked faces).
void update_mass_fluxes(const Grid& grid, FlowState& state);
/// Net outflow sum_out F of each cell [kg/s] into `out` (padded layout).
void net_outflow(const Grid& grid, const FlowState& state, std::vector<double>& out);

}  // namespace kiln::fluid
