#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Wen & Yu (1966), Chem. Eng. Prog. Symp. Ser. 62, 100, as in Gidaspow (1994) eq. 5.68 and the
/// rocky seed eq. 26: with the superficial-slip Reynolds number x = eps Re,
///   Cd = 24/x (1 + 0.15 x^0.687)   (x < 1000),   Cd = 0.44   (x >= 1000)
///   beta_vol = 3/4 Cd eps (1 - eps) rho |w| eps^-2.65 / d        [kg/(m3 s)]
/// Per particle (beta_vol V_p / (1 - eps)): beta = pi/8 mu d (x Cd) eps^-2.65. Fitted for eps >= 0.8.
/// Returns x Cd(x), finite at x = 0.
[[nodiscard]] double wen_yu_cd_re(double superficial_reynolds);
/// beta [kg/s] of one particle.
[[nodiscard]] double wen_yu_coefficient(const DragSample& s);

class WenYu final : public DragLawBatch<WenYu> {
 public:
  explicit WenYu(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const { return wen_yu_coefficient(s); }
};

}  // namespace kiln::particles
