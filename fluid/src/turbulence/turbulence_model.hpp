#pragma once
// Turbulence closures add an eddy viscosity to the molecular one. Without a [fluid.turbulence]
// table the flow is laminar and nothing is built. A transported closure (turbulence/k_epsilon.hpp)
// also keeps its own fields on the cell layout (attach), gives the wall shear of its wall functions
// (set_wall_viscosity), advances its fields after the projection (advance) and names them for the
// restart files (fields); the constant eddy viscosity has none of these.
//
// Every closure also carries heat and vapour by the Reynolds analogy (gradient-diffusion
// hypothesis; Launder & Spalding 1974, eq. 2.1-2.3 with sigma_h = Pr_t): the solver diffuses T
// with k_eff = k + c_p mu_t / Pr_t and Y with rho D_eff = rho D + mu_t / Sc_t, where
// mu_t = mu_eff - mu of the cell. The defaults Pr_t = 0.85 and Sc_t = 0.7 are Fluent's (theory
// guide, "turbulent heat transport" and "mass diffusion in turbulent flows").
#include <array>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "equations/flow_state.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

class Grid;
class Boundaries;
struct Limiter;

/// A closure's named arrays on the padded layout (restart files, output).
using TurbulenceFields = std::vector<std::pair<std::string, std::vector<double>*>>;

class TurbulenceModel {
 public:
  /// Reads turbulent_prandtl and turbulent_schmidt, common to every closure.
  explicit TurbulenceModel(const Params& p)
      : prandtl_(p.number_or("turbulent_prandtl", 0.85, Range::positive())),
        schmidt_(p.number_or("turbulent_schmidt", 0.7, Range::positive())) {}
  virtual ~TurbulenceModel() = default;
  /// Adds the eddy viscosity [Pa s] of each cell to mu_eff (which holds the molecular value).
  virtual void add_eddy_viscosity(const FlowState& state, std::vector<double>& mu_eff) const = 0;
  /// Once, before the first step and before add_eddy_viscosity: the grid, boundaries and the scalar
  /// limiter the closure's own equations use, and the initial state (the objects outlive the model).
  virtual void attach(const Grid&, const Boundaries&, const Limiter&, const FlowState&) {}
  /// Wall functions: fills state.mu_wall (flow_state.hpp); leaves it empty for no-slip walls.
  virtual void set_wall_viscosity(const FlowState&, std::array<std::vector<double>, 3>&) const {}
  /// After the projection: advances the closure's fields over dt with the step's mass fluxes.
  virtual void advance(const FlowState&, double /*dt_s*/) {}
  /// The arrays the closure carries from one step to the next.
  virtual TurbulenceFields fields() { return {}; }
  /// Pr_t = c_p mu_t / k_t: the eddy viscosity's share that carries heat.
  [[nodiscard]] double turbulent_prandtl() const { return prandtl_; }
  /// Sc_t = mu_t / (rho D_t): the eddy viscosity's share that carries vapour.
  [[nodiscard]] double turbulent_schmidt() const { return schmidt_; }

 private:
  double prandtl_;
  double schmidt_;
};

/// A constant effective (turbulent) viscosity everywhere: the simplest closure, used by dryer
/// models that tune one mixing viscosity.
class ConstantEddyViscosity final : public TurbulenceModel {
 public:
  explicit ConstantEddyViscosity(const Params& p)
      : TurbulenceModel(p), mu_t_(p.number("eddy_viscosity_Pa_s", Range::non_negative())) {}
  void add_eddy_viscosity(const FlowState&, std::vector<double>& mu_eff) const override {
    for (auto& m : mu_eff) m += mu_t_;
  }

 private:
  double mu_t_;
};

std::span<const ModelEntry<TurbulenceModel>> turbulence_models();

}  // namespace kiln::fluid
