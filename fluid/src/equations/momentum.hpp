#pragma once
// Momentum predictor of the volume-averaged gas equations on the staggered grid (backward Euler):
//
//   rho eps (u* - u^n)/dt + div(rho eps u u*) - u* div(rho eps u) = -eps grad p^n + div(eps mu_eff grad u*)
//                                                                  + eps (rho - rho_ref) g + f_explicit - beta u*
//
// (zhou-2025-coke-silo-cfd-dem.txt eq. 2; vertical-powder-dryer-liquid-bridge.txt eq. 2; Rocky seed
// eq. 16 and 29, with the drag split into the implicit -beta u and an explicit part). Convection is
// written in advective form (conservative flux minus u times continuity) with implicit upwind
// coefficients and a deferred correction to the chosen scheme (for central differences this is
// unconditionally stable in the linear, von Neumann, sense); at steady state the correction is
// converged, so the result is that of the chosen scheme. The drag
// coefficient beta sits on the diagonal, so a dense bed (beta >> rho eps/dt) stays stable.
#include <array>

#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "grid/grid.hpp"
#include "linear_solvers/stencil.hpp"

namespace kiln::fluid {

/// Convection of momentum: implicit upwind plus a deferred correction to central differences
/// (second order, unbounded at high cell Reynolds number), to a van Leer-limited face value
/// (second order where smooth, bounded: the default) or none (first-order upwind).
enum class MomentumScheme { central, limited, upwind };

struct MomentumSettings {
  MomentumScheme scheme = MomentumScheme::limited;
  bool krylov = false;          // BiCGSTAB instead of red-black Gauss-Seidel
  double tolerance = 1e-6;      // Gauss-Seidel: max change / velocity scale; BiCGSTAB: relative residual
  int max_iterations = 200;
};

class MomentumPredictor {
 public:
  MomentumPredictor(const Grid& grid, const Boundaries& boundaries, MomentumSettings settings);
  /// Replaces state.u[d] by the predicted velocities u* for every direction; `u_old` holds u^n.
  /// Returns the worst solver report over the directions; its residual is relative (Gauss-Seidel: the
  /// last sweep's largest change over the velocity scale), non-finite when a solve broke down.
  /// Gravity acts through (rho - rho_ref) g: the pressure solved for is p - rho_ref g.(x - origin)
  /// (the hydrostatic part of a gas of density rho_ref is taken out, so pressure outlets on vertical
  /// sides do not drive a flow). Along a periodic direction no hydrostatic pressure can build up, so
  /// there the whole of rho g acts (this drives periodic channel flow). With a Boussinesq gas the
  /// buoyancy term takes state.rho_buoyancy instead of rho.
  SolveReport predict(FlowState& state, const std::array<std::vector<double>, 3>& u_old, double dt,
                      const std::array<double, 3>& gravity, double rho_ref);

 private:
  void assemble(int d, const FlowState& s, const std::vector<double>& u_old, double dt, const std::array<double, 3>& g,
                double rho_ref);
  void set_upper_outlet_faces(int d, const std::vector<FaceKind>& kind, std::vector<double>& u) const;

  const Grid& grid_;
  const Boundaries& bc_;
  MomentumSettings settings_;
  Stencil7 system_;
  std::vector<double> em_;  // eps * mu_eff per cell
};

}  // namespace kiln::fluid
