#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Ergun (1952), Chem. Eng. Prog. 48, 89, in Gidaspow's (1994) two-fluid form (eq. 5.67):
///   beta_vol = 150 (1 - eps)^2 mu / (eps d^2) + 1.75 (1 - eps) rho |w| / d     [kg/(m3 s)]
/// Per particle (beta_vol V_p / (1 - eps)): beta = pi mu d / 6 (150 (1 - eps) / eps + 1.75 Re).
/// A fixed bed then has eps grad p = n beta u_g = Ergun's pressure drop.
[[nodiscard]] double ergun_coefficient(const DragSample& s);

/// Gidaspow (1994), Multiphase Flow and Fluidization, Academic Press, eq. 5.67-5.68: Ergun below
/// eps = 0.8 and Wen-Yu at and above it. The switch is discontinuous (a jump of up to ~2x at
/// eps = 0.8); huilin_gidaspow blends the two smoothly.
class Gidaspow final : public DragLawBatch<Gidaspow> {
 public:
  explicit Gidaspow(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const;
};

}  // namespace kiln::particles
