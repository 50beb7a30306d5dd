#pragma once
// Turbulence closures add an eddy viscosity to the molecular one. Without a [fluid.turbulence]
// table the flow is laminar and nothing is built. A k-epsilon model would be one more row in
// turbulence_models(): it would keep k and epsilon on the cell layout, advance them with the
// ScalarTransport machinery in advance_turbulence() and return mu_t = rho C_mu k^2/epsilon.
#include <memory>
#include <span>

#include "equations/flow_state.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::fluid {

class TurbulenceModel {
 public:
  virtual ~TurbulenceModel() = default;
  /// Adds the eddy viscosity [Pa s] of each cell to mu_eff (which holds the molecular value).
  virtual void add_eddy_viscosity(const FlowState& state, std::vector<double>& mu_eff) const = 0;
};

/// A constant effective (turbulent) viscosity everywhere: the simplest closure, used by dryer
/// models that tune one mixing viscosity.
class ConstantEddyViscosity final : public TurbulenceModel {
 public:
  explicit ConstantEddyViscosity(const Params& p)
      : mu_t_(p.number("eddy_viscosity_Pa_s", Range::non_negative())) {}
  void add_eddy_viscosity(const FlowState&, std::vector<double>& mu_eff) const override {
    for (auto& m : mu_eff) m += mu_t_;
  }

 private:
  double mu_t_;
};

std::span<const ModelEntry<TurbulenceModel>> turbulence_models();

}  // namespace kiln::fluid
