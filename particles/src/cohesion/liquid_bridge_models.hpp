#pragma once
// The capillary laws of [cohesion] (registry.cpp): Mikami et al. 1998 (the seed's eq. 10-16) and
// Willett et al. 2000. Both use the rupture distance of seed eq. 19 and the viscous forces of
// eq. 17-18 (bridge_kernel.hpp).
#include "cohesion/bridge_kernel.hpp"

namespace kiln::particles::cohesion {

/// Mikami, Kamiya & Horio 1998 regression (seed eq. 10-16), with its own coefficients between two
/// particles and between a particle and a wall. The coefficients and the force at contact depend only
/// on R and V: those of the last bridge are kept (a fixed-volume bed of equal spheres computes them
/// once, and its touching bridges need no exponential).
struct MikamiLaw {
  double surface_tension = 0, theta = 0;
  explicit MikamiLaw(const BridgeLiquid& l) : surface_tension(l.surface_tension_N_per_m), theta(l.contact_angle_rad) {}

  struct Cache {
    double radius = -1, volume = -1, at_contact = 0;
    MikamiCoefficients k;
  };
  double pair(Cache& c, double radius_m, double separation_m, double volume_m3) const {
    return force(c, radius_m, separation_m, volume_m3, false);
  }
  double wall(Cache& c, double radius_m, double separation_m, double volume_m3) const {
    return force(c, radius_m, separation_m, volume_m3, true);
  }

 private:
  double force(Cache& c, double radius_m, double separation_m, double volume_m3, bool wall) const {
    if (radius_m != c.radius || volume_m3 != c.volume) {
      const double v_hat = volume_m3 / (radius_m * radius_m * radius_m);
      c.k = wall ? mikami_wall_coefficients(v_hat, theta) : mikami_pair_coefficients(v_hat, theta);
      c.radius = radius_m;
      c.volume = volume_m3;
      c.at_contact = mikami_force(c.k, radius_m, 0.0, surface_tension);
    }
    return separation_m <= 0 ? c.at_contact : mikami_force(c.k, radius_m, separation_m, surface_tension);
  }
};

/// Willett et al. 2000 closed form; a wall is the plane limit of the harmonic-mean radius, 2 R. At
/// contact (S+ = 0) the force is 2 pi R gamma cos(theta), taken without the square root.
struct WillettLaw {
  double surface_tension = 0, theta = 0, at_contact_per_radius = 0;
  explicit WillettLaw(const BridgeLiquid& l)
      : surface_tension(l.surface_tension_N_per_m), theta(l.contact_angle_rad),
        at_contact_per_radius(2.0 * M_PI * l.surface_tension_N_per_m * std::cos(l.contact_angle_rad)) {}

  struct Cache {};
  double pair(Cache&, double radius_m, double separation_m, double volume_m3) const {
    if (separation_m <= 0) return at_contact_per_radius * radius_m;
    return willett_force(radius_m, separation_m, volume_m3, surface_tension, theta);
  }
  double wall(Cache& c, double radius_m, double separation_m, double volume_m3) const {
    return pair(c, 2.0 * radius_m, separation_m, volume_m3);
  }
};

using LiquidBridgeMikami = BridgeModel<MikamiLaw>;
using LiquidBridgeWillett = BridgeModel<WillettLaw>;

}  // namespace kiln::particles::cohesion
