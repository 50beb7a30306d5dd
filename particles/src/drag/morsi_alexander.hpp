#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Morsi & Alexander (1972), J. Fluid Mech. 55(2), 193, Table 1: the standard drag curve of a
/// sphere fitted piecewise as Cd = a1 + a2/Re + a3/Re^2 over eight Re ranges from 0 to 5e4
/// (beyond 5e4 the last range is extended). Returned as Cd Re = a1 Re + a2 + a3/Re.
[[nodiscard]] double morsi_alexander_cd_re(double reynolds);

class MorsiAlexander final : public DragLawBatch<MorsiAlexander> {
 public:
  explicit MorsiAlexander(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const {
    return beta_from_cd_re(morsi_alexander_cd_re(particle_reynolds(s)), s.gas_viscosity_Pa_s, s.diameter_m);
  }
};

}  // namespace kiln::particles
