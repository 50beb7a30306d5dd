#pragma once
// The capillary laws of [cohesion] (registry.cpp): Mikami et al. 1998 (the seed's eq. 10-16) and
// Willett et al. 2000. Both use the rupture distance of seed eq. 19 and the viscous forces of
// eq. 17-18 (bridge_kernel.hpp).
#include "cohesion/bridge_kernel.hpp"

namespace kiln::particles::cohesion {

/// Mikami, Kamiya & Horio 1998 regression (seed eq. 10-16), with its own coefficients between two
/// particles and between a particle and a wall. The coefficients depend only on V / R^3: the last
/// ones are kept (a fixed-volume bed of equal spheres computes them once).
struct MikamiLaw {
  double surface_tension = 0, theta = 0;
  explicit MikamiLaw(const BridgeLiquid& l) : surface_tension(l.surface_tension_N_per_m), theta(l.contact_angle_rad) {}

  double pair(double radius_m, double separation_m, double volume_m3) const {
    return mikami_force(coefficients(pair_, volume_m3 / (radius_m * radius_m * radius_m), false), radius_m,
                        separation_m, surface_tension);
  }
  double wall(double radius_m, double separation_m, double volume_m3) const {
    return mikami_force(coefficients(wall_, volume_m3 / (radius_m * radius_m * radius_m), true), radius_m,
                        separation_m, surface_tension);
  }

 private:
  struct Cache {
    double v_hat = -1;
    MikamiCoefficients k;
  };
  const MikamiCoefficients& coefficients(Cache& c, double v_hat, bool wall) const {
    if (v_hat != c.v_hat) {
      c.k = wall ? mikami_wall_coefficients(v_hat, theta) : mikami_pair_coefficients(v_hat, theta);
      c.v_hat = v_hat;
    }
    return c.k;
  }
  mutable Cache pair_, wall_;  // the bridge pass is serial
};

/// Willett et al. 2000 closed form; a wall is the plane limit of the harmonic-mean radius, 2 R.
struct WillettLaw {
  double surface_tension = 0, theta = 0;
  explicit WillettLaw(const BridgeLiquid& l) : surface_tension(l.surface_tension_N_per_m), theta(l.contact_angle_rad) {}

  double pair(double radius_m, double separation_m, double volume_m3) const {
    return willett_force(radius_m, separation_m, volume_m3, surface_tension, theta);
  }
  double wall(double radius_m, double separation_m, double volume_m3) const {
    return willett_force(2.0 * radius_m, separation_m, volume_m3, surface_tension, theta);
  }
};

using LiquidBridgeMikami = BridgeModel<MikamiLaw>;
using LiquidBridgeWillett = BridgeModel<WillettLaw>;

}  // namespace kiln::particles::cohesion
