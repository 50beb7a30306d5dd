#pragma once
#include "drag/drag_law.hpp"

namespace kiln::particles {

/// Ganser (1993), Powder Technol. 77, 143 (rocky seed eq. 22-24): drag of isometric non-spherical
/// particles through the Stokes and Newton shape factors of the sphericity phi (surface of the
/// volume-equivalent sphere / particle surface), with d_p the volume-equivalent diameter, the
/// projected-area diameter taken equal to it (isometric shapes) and no wall (d_p / D -> 0):
///   K1 = (1/3 + 2/3 phi^-1/2)^-1                       (eq. 23)
///   K2 = 10^(1.8148 (-log10 phi)^0.5743)               (eq. 24)
///   Cd / K2 = 24/(Re K1 K2) (1 + 0.1118 (Re K1 K2)^0.6567) + 0.4305 / (1 + 3305/(Re K1 K2))   (eq. 22)
/// valid for Re K1 K2 <= 1e5. phi = 1 gives a sphere (K1 = K2 = 1).
struct GanserShape {
  double stokes_factor = 1;  // K1
  double newton_factor = 1;  // K2
};
[[nodiscard]] GanserShape ganser_shape(double sphericity);
/// Cd Re of eq. 22 (finite at Re = 0: 24 / K1).
[[nodiscard]] double ganser_cd_re(double reynolds, const GanserShape& shape);

class Ganser final : public DragLawBatch<Ganser> {
 public:
  explicit Ganser(const Params& p);
  [[nodiscard]] double one(const DragSample& s) const {
    return beta_from_cd_re(ganser_cd_re(particle_reynolds(s), shape_), s.gas_viscosity_Pa_s, s.diameter_m);
  }

 private:
  GanserShape shape_;
};

}  // namespace kiln::particles
