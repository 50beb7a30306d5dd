#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Li & Mason (2002), Drying Technology 20(2), 255, eq. 6-7 (li-mason-2002-dem-air-drying.txt):
/// the single-particle Cd_s (Schiller-Naumann, eq. 5) corrected for the neighbours in
/// Richardson-Zaki form, Cd = Cd_s eps^-n (eq. 6), with the exponent obtained by equating it with
/// Gibilaro et al.'s (1985) improved Ergun equation (Ergun matched at eps = 0.4, eps^-4.8):
///   n = 2.8 - log[ 0.4^1.8 / (3 Cd_s) (7 + 600 (1 - 0.4) / (eps Re)) ] / log eps        (eq. 7)
/// (the seed's typesetting of eq. 7 is damaged; this is the reading that matches its derivation).
/// Hence Cd = 0.4^1.8 / 3 (7 + 360 / (eps Re)) eps^-2.8 for every eps, which is evaluated here in
/// that form (no 0/0 at eps = 1). Li-Mason's F_D = Cd pi d^2/8 rho |w| w is the whole fluid force
/// on the particle (pressure share included); the model-A drag of drag_law.hpp is eps times it:
///   beta = pi/8 mu d eps Cd Re.
/// At eps = 0.4 this is Ergun's drag exactly (tested); at eps = 1 Gibilaro's single sphere,
/// Cd = 23.1/Re + 0.448.
[[nodiscard]] double richardson_zaki_exponent(double porosity, double reynolds);  // n of eq. 7 (eps < 1)
[[nodiscard]] double richardson_zaki_cd_re(double porosity, double reynolds);     // Cd Re of eq. 6

class RichardsonZaki final : public DragLawBatch<RichardsonZaki> {
 public:
  explicit RichardsonZaki(const Params&) {}
  [[nodiscard]] double one(const DragSample& s) const {
    return s.porosity *
           beta_from_cd_re(richardson_zaki_cd_re(s.porosity, particle_reynolds(s)), s.gas_viscosity_Pa_s, s.diameter_m);
  }
};

}  // namespace kiln::particles
