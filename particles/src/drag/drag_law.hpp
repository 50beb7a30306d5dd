#pragma once
// Gas-particle drag laws ([drag] model = "..."; one registry row per law in drag/registry.cpp).
//
// Every law gives the per-particle drag coefficient beta_i [kg/s] of
//     F_drag,i = beta_i (u_g - u_p,i)
// with u_g the interstitial gas velocity at the particle. The particle side applies F_drag,i in the
// DEM and sends sum_i w_ic beta_i / V_c (the implicit coefficient) and sum_i w_ic beta_i u_p,i / V_c
// to the fluid, whose momentum source is then  drag_momentum_explicit - drag_coefficient u_g.
//
// Convention (Gidaspow 1994 two-fluid "model A", also used by Rocky-Fluent, rocky seed eq. 17-19):
// beta carries only the drag; the pressure-gradient force -V_p grad p acts on the particles
// separately ([drag] pressure_gradient_force) and the gas momentum equation carries -eps grad p.
// With this convention a fixed bed of n particles per m3 satisfies eps grad p = n beta u_g (tested
// against Ergun's pressure drop for the dense-bed laws).
//
// The physics is in common, kiln/correlations/drag.hpp (paper and equation numbers there), shared
// with the fluid's prescribed-bed drag; a law here only adapts one of those functions to a batch of
// DragSamples.
#include <memory>
#include <span>

#include "kiln/bridge/fields.hpp"
#include "kiln/correlations/drag.hpp"
#include "kiln/registry/model_registry.hpp"

namespace kiln::particles {

/// The gas around one particle as a drag law sees it.
struct DragSample {
  double diameter_m = 0;              // volume-equivalent diameter
  double slip_speed_m_per_s = 0;      // |u_g - u_p|, interstitial
  double gas_density_kg_per_m3 = 0;
  double gas_viscosity_Pa_s = 0;
  double porosity = 1;                // gas volume fraction around the particle, (0, 1]
};

/// Particle Reynolds number on the interstitial slip, rho_g d |u_g - u_p| / mu_g (rocky seed eq. 21).
[[nodiscard]] double particle_reynolds(const DragSample& s);
/// Pressure-gradient force on a particle, -V_p grad p [N] (rocky seed eq. 17), per component.
[[nodiscard]] double pressure_gradient_force(double particle_volume_m3, double pressure_gradient_Pa_per_m);

class DragLaw {
 public:
  virtual ~DragLaw() = default;
  /// beta_i [kg/s] of every particle in the batch (one virtual call per batch).
  virtual void coefficients(std::span<const DragSample> samples, std::span<double> beta_kg_per_s) const = 0;
  /// The same for one particle (tests, diagnostics).
  [[nodiscard]] virtual double coefficient(const DragSample& s) const = 0;
  /// What a coupled run exchanges for it: beta and the explicit momentum to the gas, from the gas
  /// velocity, density and viscosity (a law that needs more fields says so here).
  [[nodiscard]] virtual bridge::FieldUse exchanged_fields() const {
    using enum bridge::FieldId;
    return {.writes = {drag_coefficient, drag_momentum_explicit}, .reads = {{gas_velocity}, {gas_density}, {gas_viscosity}}};
  }
};

/// Adapts a law's per-particle function `double one(const DragSample&) const` to batches.
template <class Law>
class DragLawBatch : public DragLaw {
 public:
  void coefficients(std::span<const DragSample> samples, std::span<double> beta) const final {
    const auto& law = static_cast<const Law&>(*this);
    for (std::size_t i = 0; i < samples.size(); ++i) beta[i] = law.one(samples[i]);
  }
  [[nodiscard]] double coefficient(const DragSample& s) const final { return static_cast<const Law&>(*this).one(s); }
};

/// A law whose beta_i is one of kiln::drag's functions of (eps, Re, mu, d), without parameters.
template <double (*Beta)(double porosity, double reynolds, double viscosity, double diameter)>
class CorrelationDrag final : public DragLawBatch<CorrelationDrag<Beta>> {
 public:
  explicit CorrelationDrag(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const {
    return Beta(s.porosity, particle_reynolds(s), s.gas_viscosity_Pa_s, s.diameter_m);
  }
};

std::span<const ModelEntry<DragLaw>> drag_laws();

}  // namespace kiln::particles
