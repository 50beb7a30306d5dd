#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Di Felice (1994), Int. J. Multiphase Flow 20(1), 153: the single-sphere drag at the superficial
/// slip (x = eps Re, Dallavalle's Cd = (0.63 + 4.8 x^-1/2)^2, Di Felice eq. 3) times the voidage
/// function eps^-chi with
///   chi = 3.7 - 0.65 exp(-(1.5 - log10 x)^2 / 2)                         (Di Felice eq. 8)
/// Di Felice's force F = Cd pi d^2/8 rho eps^2 |w| w eps^-chi balances the buoyant weight in a
/// fluidised bed, which is the model-A drag divided by eps (drag_law.hpp): so here
///   beta = eps F / |w| = pi/8 mu d (0.63 sqrt(x) + 4.8)^2 eps^(2 - chi).
/// At eps = 1 and Re -> 0 this is 2.88 pi mu d (Dallavalle's 23.04/Re, 4 % below Stokes).
[[nodiscard]] double di_felice_exponent(double superficial_reynolds);
[[nodiscard]] double di_felice_cd_re(double superficial_reynolds);  // x Cd(x) = (0.63 sqrt(x) + 4.8)^2

class DiFelice final : public DragLawBatch<DiFelice> {
 public:
  explicit DiFelice(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const;
};

}  // namespace kiln::particles
