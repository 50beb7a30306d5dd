#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Lu Huilin & Gidaspow (2003), Ind. Eng. Chem. Res. 42, 2390 (rocky seed eq. 25-28): Ergun and
/// Wen-Yu blended by
///   psi = arctan(150 * 1.75 (0.8 - eps)) / pi + 0.5,   beta = psi beta_Ergun + (1 - psi) beta_WenYu
/// which is smooth in eps (psi = 1/2 at eps = 0.8, > 0.99 below 0.79, < 0.01 above 0.81).
[[nodiscard]] double huilin_gidaspow_ergun_weight(double porosity);

class HuilinGidaspow final : public DragLawBatch<HuilinGidaspow> {
 public:
  explicit HuilinGidaspow(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const;
};

}  // namespace kiln::particles
