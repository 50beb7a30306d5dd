#pragma once
// Bounded transport of a gas scalar in conservative form,
//   d(m phi)/dt + sum_f F_f phi_f = sum_f Gamma_f A_f (phi_nb - phi_P)/h + V S,   m = rho eps V,
// for the gas energy (phi = T - T_ref, Gamma = eps k_eff/c_p, S = (q + q_vap)/c_p; zhou-2025 eq. 6,
// vertical-powder-dryer eq. 20, Li-Mason eq. 35-37 without the kinetic part) and the vapour mass
// fraction (phi = Y, Gamma = eps rho D_eff, S = vapour source; zhou-2025 eq. 7); k_eff and D_eff
// include the turbulent parts when there is a turbulence closure (turbulence/turbulence_model.hpp).
//
// Explicit TVD (flux-limited) fluxes with Heun's two-stage SSP Runge-Kutta, sub-cycled inside the
// flow step so that dt_sub (sum_f |F_f| + sum_f Gamma_f A/h) <= 0.9 m for every cell: each stage is
// then a convex combination of neighbour values, so phi stays within the range of its neighbours
// and boundary values (plus the sources), and faces telescope so the stored amount changes by
// exactly (in - out + wall + source) up to rounding.
#include <functional>
#include <vector>

#include "boundaries/boundaries.hpp"
#include "equations/flow_state.hpp"
#include "equations/limiters.hpp"
#include "grid/grid.hpp"

namespace kiln::fluid {

struct ScalarEquation {
  // temperature and vapour take their boundary values from the patches; `other` from patch_values
  enum class Quantity { temperature, vapour, other } quantity;
  std::vector<double>* phi;           // transported variable on the layout
  const std::vector<double>* gamma;   // diffusion coefficient per cell, kg/(m s)
  const std::vector<double>* source;  // S per cell (phi units * kg/(m^3 s)), or nullptr
  double offset = 0.0;                // phi = physical value - offset (T_ref for temperature)
  // Quantity::other: the inflow value per patch (index in Boundaries::patches()), NaN where the
  // patch holds none (zero flux at walls; zero gradient at outlets)
  const std::vector<double>* patch_values = nullptr;
  // an implicit sink -sink * phi per cell, kg/(m^3 s) (>= 0), or nullptr: applied after each
  // sub-step as phi / (1 + dt_sub sink V / m), which keeps a positive phi positive for any sink
  // (turbulence/k_epsilon.hpp: the dissipation of k and epsilon)
  const std::vector<double>* sink = nullptr;
  /// With a local heat capacity phi is the sensible enthalpy c_bar(T, Y) (T - T_ref) [J/kg]: this
  /// gives it for a boundary's temperature T [K] and vapour mass fraction Y (offset 0); else nullptr.
  const std::function<double(double, double)>* enthalpy = nullptr;
};

/// Integrals over one call (phi units * kg): through boundaries, walls and from sources.
struct ScalarLedger {
  double in = 0.0;
  double out = 0.0;
  double wall = 0.0;
  double source = 0.0;
  int substeps = 0;
};

class ScalarTransport {
 public:
  ScalarTransport(const Grid& grid, const Boundaries& boundaries, const Limiter& limiter);
  /// Advances phi over dt; the mass fluxes in `state` must satisfy continuity between eps_old and
  /// eps (and the mass source, if any) over dt.
  ScalarLedger advance(const FlowState& state, const ScalarEquation& eq, double dt);

 private:
  void fluxes(const FlowState& s, const ScalarEquation& eq, const std::vector<double>& phi, double weight,
              ScalarLedger& ledger);
  template <class Mass>
  double apply_sink(const std::vector<double>& sink, std::vector<double>& phi, double ds, Mass&& mass);

  const Grid& grid_;
  const Boundaries& bc_;
  const Limiter& limiter_;
  std::array<std::vector<double>, 3> G_;  // face fluxes of phi along +d
  std::vector<double> q0_, q1_, phi1_, rate_, m_old_, m_new_;
};

}  // namespace kiln::fluid
