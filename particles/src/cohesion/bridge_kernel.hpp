#pragma once
// The bridge loops every cohesion model shares: forming, keeping and rupturing the bridges of the
// listed pairs and wall candidates, their volume, and the capillary plus viscous force and torque.
// A model supplies only its capillary law as a small struct `Law` with
//   double pair(double radius_m, double separation_m, double volume_m3) const;  // capillary radius
//   double wall(double particle_radius_m, double separation_m, double volume_m3) const;
// (attractive force [N], separation >= 0) which the compiler inlines, and derives from
// BridgeModel<Law> (below).
//
// Bridge state: PairList::bridge / WallList::bridge hold each bridge's liquid volume [m3] (0: none),
// carried across list rebuilds like the contact history. A bridge forms when the two surfaces touch
// and lasts while the separation stays below the rupture distance H_cr(V) (seed eq. 19).
//
// Liquid (BridgeLiquid): either the seed's fixed volume, or the particles' own surface water. With
// surface water a step first decides which bridges exist and counts them per particle (n_i), then
// gives each bridge V = f (W_i / n_i + W_j / n_j) / rho_l (a wall gives nothing): particle i's
// bridged water f W_i is shared equally among its n_i bridges, the rest (1 - f) W_i stays on its
// surface. The water stays the particle's (it is in ThermalCore's moisture, and evaporates from
// there), so the books hold it as before; a rupture returns the bridge's share to its particles'
// other bridges or surface at the next step, and evaporation shrinks every bridge of the particle.
#include <algorithm>
#include <cmath>

#include "cohesion/cohesion_model.hpp"
#include "cohesion/liquid_bridge.hpp"

namespace kiln::particles::cohesion {

using dem::Vec3;

/// Unit normal from partner j to particle i and the centre distance of listed pair kk of owner i.
struct PairGeometry {
  Vec3 n;
  double distance = 0;
  double r2 = 0;
};

inline PairGeometry pair_geometry(const dem::ParticleArrays& p, const dem::PairList& L, const dem::Domain& dom,
                                  std::size_t i, std::size_t kk) {
  const auto j = static_cast<std::size_t>(L.partner[kk]);
  double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
  if (L.image[kk] != dem::Domain::no_image) {
    const Vec3 sh = dom.image_shift(L.image[kk]);
    dx -= sh.x; dy -= sh.y; dz -= sh.z;
  }
  PairGeometry g;
  g.r2 = dx * dx + dy * dy + dz * dz;
  g.distance = std::sqrt(g.r2);
  const double inv = g.distance > 0 ? 1.0 / g.distance : 0.0;
  g.n = {dx * inv, dy * inv, dz * inv};
  return g;
}

/// Calls f(i, k) for every listed pair k of every owner i, in list order.
template <class F>
void for_each_pair(const dem::PairList& L, F&& f) {
  for (std::size_t i = 0; i < L.owners(); ++i)
    for (auto k = static_cast<std::size_t>(L.offset[i]); k < static_cast<std::size_t>(L.offset[i + 1]); ++k) f(i, k);
}

/// Calls f(i, k) for every wall candidate k of every slot i.
template <class F>
void for_each_wall_candidate(const dem::WallList& W, F&& f) {
  for (std::size_t i = 0; i + 1 < W.offset.size(); ++i)
    for (auto k = static_cast<std::size_t>(W.offset[i]); k < static_cast<std::size_t>(W.offset[i + 1]); ++k) f(i, k);
}

/// Capillary plus viscous force on the particle of a bridge (n from the partner to the particle, vc
/// the particle's velocity relative to the partner at the contact point): -F_cap n, the normal
/// lubrication force of seed eq. 18 and the tangential one of eq. 17 at H = max(H, ratio x R_v).
inline Vec3 bridge_force(double capillary_N, double viscous_radius_m, double separation_m, const Vec3& n,
                         const Vec3& vc, const BridgeLiquid& liq) {
  Vec3 f = (-capillary_N) * n;
  if (liq.viscosity_Pa_s > 0) {
    const double h = std::max(separation_m, liq.min_separation_ratio * viscous_radius_m);
    const double vn = dem::dot(vc, n);
    const Vec3 vt = vc - vn * n;
    f -= (viscous_normal_coefficient(liq.viscosity_Pa_s, viscous_radius_m, h) * vn) * n;
    f -= viscous_tangential_coefficient(liq.viscosity_Pa_s, viscous_radius_m, h) * vt;
  }
  return f;
}

/// Surface-water bridges, first half of a step: which bridges exist now (formed at contact when
/// either particle has surface water; ruptured beyond H_cr of their last volume or below the
/// smallest volume), and how many each particle holds (ParticleArrays::bridges).
inline void count_bridges(const BridgeLiquid& liq, BridgeContext& c) {
  auto& p = c.p;
  auto& L = c.pairs;
  std::fill(p.bridges.begin(), p.bridges.end(), 0);
  const double theta = liq.contact_angle_rad;
  for_each_pair(L, [&](std::size_t i, std::size_t k) {
    const auto j = static_cast<std::size_t>(L.partner[k]);
    double& v = L.bridge[k];
    const PairGeometry g = pair_geometry(p, L, c.domain, i, k);
    const double ri = p.radius[i], rj = p.radius[j], sep = g.distance - ri - rj;
    if (v <= 0) {
      if (sep >= 0 || p.surface_water_kg[i] + p.surface_water_kg[j] <= 0) return;
      v = 1.0;  // formed: its volume follows in bridge_pass
    } else {
      const double rh = 2.0 * ri * rj / (ri + rj);
      if (sep >= rupture_distance(v, theta) || v < liq.min_volume_ratio * rh * rh * rh) {
        v = 0;
        return;
      }
    }
    ++p.bridges[i];
    ++p.bridges[j];
  });
  for_each_wall_candidate(c.walls, [&](std::size_t i, std::size_t k) {
    const double ri = p.radius[i];
    const dem::WallContactPoint& g = c.geometry[k];
    double& v = c.walls.bridge[k];
    if (v <= 0) {
      if (!g.touching || g.distance >= ri || p.surface_water_kg[i] <= 0) return;
      v = 1.0;
    } else if (g.distance <= -0.5 * ri || g.distance - ri >= rupture_distance(v, theta) ||
               v < liq.min_volume_ratio * ri * ri * ri) {
      v = 0;
      return;
    }
    ++p.bridges[i];
  });
}

/// One step of every bridge: volume, existence (fixed volume: formed at contact, ruptured beyond
/// H_cr), forces and torques; the statistics of the step into c.stats.
template <class Law>
void bridge_pass(const Law& law, const BridgeLiquid& liq, BridgeContext& c) {
  auto& p = c.p;
  auto& L = c.pairs;
  const bool water = liq.from_surface_water;
  if (water) count_bridges(liq, c);
  const double theta = liq.contact_angle_rad, shape = 4.0 / 3.0 * M_PI;
  const double share = liq.bridged_water_fraction / liq.density_kg_per_m3;
  BridgeStats stats;
  for_each_pair(L, [&](std::size_t i, std::size_t k) {
    const auto j = static_cast<std::size_t>(L.partner[k]);
    double& v = L.bridge[k];
    if (water && v <= 0) return;
    const PairGeometry g = pair_geometry(p, L, c.domain, i, k);
    const double ri = p.radius[i], rj = p.radius[j], rsum = ri + rj, sep = g.distance - rsum;
    const double rh = 2.0 * ri * rj / rsum;
    if (water) {
      v = share * (p.surface_water_kg[i] / p.bridges[i] + p.surface_water_kg[j] / p.bridges[j]);
      if (v <= 0) { v = 0; return; }
    } else {
      const double v_fixed = liq.volume_fraction * shape * rh * rh * rh;
      if ((v <= 0 && sep >= 0) || sep >= rupture_distance(v_fixed, theta)) { v = 0; return; }
      v = v_fixed;
    }
    const double arm_i = ri * g.distance / rsum, arm_j = rj * g.distance / rsum;
    const Vec3 vc = p.velocity(i) - p.velocity(j) - dem::cross(arm_i * p.omega(i) + arm_j * p.omega(j), g.n);
    const double f_cap = law.pair(rh, std::max(sep, 0.0), v);
    const Vec3 f = bridge_force(f_cap, 0.5 * rh, sep, g.n, vc, liq);
    const Vec3 nxf = dem::cross(g.n, f);
    p.fx[i] += f.x; p.fy[i] += f.y; p.fz[i] += f.z;
    p.fx[j] -= f.x; p.fy[j] -= f.y; p.fz[j] -= f.z;
    p.tx[i] -= arm_i * nxf.x; p.ty[i] -= arm_i * nxf.y; p.tz[i] -= arm_i * nxf.z;
    p.tx[j] -= arm_j * nxf.x; p.ty[j] -= arm_j * nxf.y; p.tz[j] -= arm_j * nxf.z;
    ++stats.pair_bridges;
    stats.capillary_force_sum_N += f_cap;
  });
  for_each_wall_candidate(c.walls, [&](std::size_t i, std::size_t k) {
    const double ri = p.radius[i];
    const dem::WallContactPoint& g = c.geometry[k];
    double& v = c.walls.bridge[k];
    if (water && v <= 0) return;
    const double sep = g.distance - ri;
    if (water) {
      v = share * p.surface_water_kg[i] / p.bridges[i];
      if (v <= 0) { v = 0; return; }
    } else {
      const double v_fixed = liq.volume_fraction * shape * ri * ri * ri;
      if (v <= 0 && (!g.touching || sep >= 0)) return;
      if (g.distance <= -0.5 * ri || sep >= rupture_distance(v_fixed, theta)) { v = 0; return; }
      v = v_fixed;
    }
    const Vec3 vc = p.velocity(i) - dem::cross(g.distance * p.omega(i), g.normal) - g.wall_velocity;
    const double f_cap = law.wall(ri, std::max(sep, 0.0), v);
    const Vec3 f = bridge_force(f_cap, ri, sep, g.normal, vc, liq);
    const Vec3 tq = (-g.distance) * dem::cross(g.normal, f);
    p.fx[i] += f.x; p.fy[i] += f.y; p.fz[i] += f.z;
    p.tx[i] += tq.x; p.ty[i] += tq.y; p.tz[i] += tq.z;
    ++stats.wall_bridges;
    stats.capillary_force_sum_N += f_cap;
  });
  c.stats = stats;
}

/// The CohesionModel of a capillary law: the shared bridge loops over it.
template <class Law>
class BridgeModel : public CohesionModel {
 public:
  explicit BridgeModel(const Params& p) : CohesionModel(p), law_(liquid_) {}
  void bridge_forces(BridgeContext& c) const override { bridge_pass(law_, liquid_, c); }
  [[nodiscard]] const Law& law() const noexcept { return law_; }

 protected:
  Law law_;
};

}  // namespace kiln::particles::cohesion
