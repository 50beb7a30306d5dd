#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Schiller & Naumann (1933), Z. Ver. Dtsch. Ing. 77, 318, with Newton's constant above Re ~ 1000:
///   Cd = max(24/Re (1 + 0.15 Re^0.687), 0.44)      (Li-Mason 2002 eq. 5; rocky seed eq. 20)
/// returned as Cd Re = max(24 (1 + 0.15 Re^0.687), 0.44 Re), finite at Re = 0 (Stokes: 24).
/// A single sphere in unbounded gas; dilute flows only (no voidage correction).
[[nodiscard]] double schiller_naumann_cd_re(double reynolds);

class SchillerNaumann final : public DragLawBatch<SchillerNaumann> {
 public:
  explicit SchillerNaumann(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const {
    return beta_from_cd_re(schiller_naumann_cd_re(particle_reynolds(s)), s.gas_viscosity_Pa_s, s.diameter_m);
  }
};

}  // namespace kiln::particles
