#pragma once
// Gas-particle transfer correlations: the Nusselt number for heat and, by the Chilton-Colburn
// heat-mass analogy (Pr -> Sc), the Sherwood number for vapour. Selected by name in
// [heat_transfer] and [mass_transfer]; one registry row per correlation (heat/registry.cpp), the
// correlations themselves in common (kiln/correlations/heat_transfer.hpp).
#include <memory>
#include <span>

#include "kiln/registry/model_registry.hpp"

namespace kiln::particles {

class TransferCorrelation {
 public:
  virtual ~TransferCorrelation() = default;
  /// Nu (with the Prandtl number) or Sh (with the Schmidt number) of one particle.
  /// `reynolds` uses the interstitial slip speed: rho_g d |u_g - u_p| / mu_g; `porosity` is the
  /// gas volume fraction around the particle (1 for a single particle).
  [[nodiscard]] virtual double number(double reynolds, double prandtl_or_schmidt, double porosity) const = 0;
};

std::span<const ModelEntry<TransferCorrelation>> transfer_correlations();

}  // namespace kiln::particles
