#pragma once
// What every cohesion model shares: forming, keeping and rupturing the bridges of the listed pairs
// (inside the contact loop, as its PairForceHook) and of the wall candidates, their volume, and the
// capillary plus viscous force. A model supplies only its capillary law as a small struct `Law` with
//   struct Cache;  // what it keeps from one bridge to the next (per owner range: threads)
//   double pair(Cache&, double radius_m, double separation_m, double volume_m3) const;  // capillary radius
//   double wall(Cache&, double particle_radius_m, double separation_m, double volume_m3) const;
// (attractive force [N], separation >= 0) which the compiler inlines into BridgeModel<Law> (below).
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

/// Squared centre distance of listed pair kk of owner i.
inline double pair_distance2(const dem::ParticleArrays& p, const dem::PairList& L, const dem::Domain& dom,
                             std::size_t i, std::size_t kk) {
  const auto j = static_cast<std::size_t>(L.partner[kk]);
  double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
  if (L.image[kk] != dem::Domain::no_image) {
    const Vec3 sh = dom.image_shift(L.image[kk]);
    dx -= sh.x; dy -= sh.y; dz -= sh.z;
  }
  return dx * dx + dy * dy + dz * dz;
}

/// Calls f(i, k) for every listed pair k of every owner i, in list order.
template <class F>
void for_each_pair(const dem::PairList& L, F&& f) {
  for (std::size_t i = 0; i < L.owners(); ++i)
    for (auto k = static_cast<std::size_t>(L.offset[i]); k < static_cast<std::size_t>(L.offset[i + 1]); ++k) f(i, k);
}

/// Capillary plus viscous force on the particle of a bridge (n from the partner to the particle, vc
/// the particle's velocity relative to the partner at the contact point): -F_cap n, the normal
/// lubrication force of seed eq. 18 and the tangential one of eq. 17 at H = max(H, ratio x R_v).
/// The coefficients at the minimum separation are kept for the last viscous radius: bridges at
/// contact, most of a bed's, then need no logarithm.
class Lubrication {
 public:
  explicit Lubrication(const BridgeLiquid& l) : liq_(&l) {}

  Vec3 force(double capillary_N, double viscous_radius_m, double separation_m, const Vec3& n, const Vec3& vc) {
    Vec3 f = (-capillary_N) * n;
    const double mu = liq_->viscosity_Pa_s;
    if (mu <= 0) return f;
    const double h_min = liq_->min_separation_ratio * viscous_radius_m;
    double cn = 0, ct = 0;
    if (separation_m > h_min) {
      cn = viscous_normal_coefficient(mu, viscous_radius_m, separation_m);
      ct = viscous_tangential_coefficient(mu, viscous_radius_m, separation_m);
    } else {
      if (viscous_radius_m != radius_) {
        radius_ = viscous_radius_m;
        cn_min_ = viscous_normal_coefficient(mu, viscous_radius_m, h_min);
        ct_min_ = viscous_tangential_coefficient(mu, viscous_radius_m, h_min);
      }
      cn = cn_min_;
      ct = ct_min_;
    }
    const double vn = dem::dot(vc, n);
    const Vec3 vt = vc - vn * n;
    f -= (cn * vn) * n;
    f -= ct * vt;
    return f;
  }

 private:
  const BridgeLiquid* liq_;
  double radius_ = -1, cn_min_ = 0, ct_min_ = 0;
};

/// H_cr(V) of seed eq. 19, kept for the last volume (a fixed-volume bed of equal spheres takes one
/// cube root per range and step).
class Rupture {
 public:
  explicit Rupture(double theta_rad) : theta_(theta_rad) {}
  [[nodiscard]] double distance(double volume_m3) {
    if (volume_m3 != volume_) {
      volume_ = volume_m3;
      distance_ = rupture_distance(volume_m3, theta_);
    }
    return distance_;
  }
  /// True when a bridge of this volume has broken at this separation (never while touching).
  bool broken(double separation_m, double volume_m3) { return separation_m > 0 && separation_m >= distance(volume_m3); }

 private:
  double theta_, volume_ = -1, distance_ = 0;
};

/// Surface-water bridges, first half of a step (serial): which bridges exist now (formed at contact
/// when either particle has surface water; ruptured beyond H_cr of their last volume or below the
/// smallest volume), and how many each particle holds (ParticleArrays::bridges).
inline void count_bridges(const BridgeLiquid& liq, BridgeContext& c) {
  auto& p = c.p;
  auto& L = c.pairs;
  std::fill(p.bridges.begin(), p.bridges.end(), 0);
  Rupture rupture(liq.contact_angle_rad);
  for_each_pair(L, [&](std::size_t i, std::size_t k) {
    const auto j = static_cast<std::size_t>(L.partner[k]);
    double& v = L.bridge[k];
    const double ri = p.radius[i], rj = p.radius[j], rsum = ri + rj, r2 = pair_distance2(p, L, c.domain, i, k);
    if (v <= 0) {
      if (r2 >= rsum * rsum || p.surface_water_kg[i] + p.surface_water_kg[j] <= 0) return;
      v = 1.0;  // formed: its volume follows in the contact loop
    } else {
      const double rh = 2.0 * ri * rj / rsum, reach = rsum + rupture.distance(v);
      if (r2 >= reach * reach || v < liq.min_volume_ratio * rh * rh * rh) {
        v = 0;
        return;
      }
    }
    ++p.bridges[i];
    ++p.bridges[j];
  });
  auto& W = c.walls;
  for (std::size_t i = 0; i + 1 < W.offset.size(); ++i) {
    const double ri = p.radius[i];
    for (auto k = static_cast<std::size_t>(W.offset[i]); k < static_cast<std::size_t>(W.offset[i + 1]); ++k) {
      const dem::WallContactPoint& g = c.geometry[k];
      double& v = W.bridge[k];
      if (v <= 0) {
        if (!g.touching || g.distance >= ri || p.surface_water_kg[i] <= 0) continue;
        v = 1.0;
      } else if (g.distance <= -0.5 * ri || rupture.broken(g.distance - ri, v) ||
                 v < liq.min_volume_ratio * ri * ri * ri) {
        v = 0;
        continue;
      }
      ++p.bridges[i];
    }
  }
}

/// The CohesionModel of a capillary law. Each owner range of the contact loop (and each slot range
/// of the wall loop) has its own caches and statistics, so that threads share nothing.
template <class Law>
class BridgeModel : public CohesionModel {
 public:
  explicit BridgeModel(const Params& p) : CohesionModel(p), law_(liquid_) {}

  void begin_step(BridgeContext& c, int ranges) const override {
    ranges_.assign(static_cast<std::size_t>(ranges), RangeState(liquid_));
    if (liquid_.from_surface_water) count_bridges(liquid_, c);
  }

  Vec3 pair_force(const dem::ParticleArrays& p, dem::PairList& L, const dem::HookedPair& a) const override {
    RangeState& s = ranges_[static_cast<std::size_t>(a.range)];
    double& v = L.bridge[a.k];
    const double ri = p.radius[a.i], rj = p.radius[a.j], rsum = ri + rj, sep = a.distance - rsum;
    const double rh = 2.0 * ri * rj / rsum;
    if (!volume(v, sep, rh, s, p, a.i, a.j, true)) return {};
    const double f_cap = law_.pair(s.pair_cache, rh, std::max(sep, 0.0), v);
    ++s.stats.pair_bridges;
    s.stats.capillary_force_sum_N += f_cap;
    return s.lubrication.force(f_cap, 0.5 * rh, sep, a.n, a.vc);
  }

  void wall_bridges(BridgeContext& c, std::int64_t s0, std::int64_t s1, int range) const override {
    RangeState& s = ranges_[static_cast<std::size_t>(range)];
    auto& p = c.p;
    auto& W = c.walls;
    for (auto i = static_cast<std::size_t>(s0); i < static_cast<std::size_t>(s1); ++i) {
      const double ri = p.radius[i];
      for (auto k = static_cast<std::size_t>(W.offset[i]); k < static_cast<std::size_t>(W.offset[i + 1]); ++k) {
        const dem::WallContactPoint& g = c.geometry[k];
        double& v = W.bridge[k];
        if (v <= 0 && (!g.touching || g.distance >= ri)) continue;
        if (g.distance <= -0.5 * ri) { v = 0; continue; }  // passed behind the wall
        const double sep = g.distance - ri;
        if (!volume(v, sep, ri, s, p, i, i, false)) continue;
        const Vec3 vc = p.velocity(i) - dem::cross(g.distance * p.omega(i), g.normal) - g.wall_velocity;
        const double f_cap = law_.wall(s.wall_cache, ri, std::max(sep, 0.0), v);
        const Vec3 f = s.lubrication.force(f_cap, ri, sep, g.normal, vc);
        const Vec3 tq = (-g.distance) * dem::cross(g.normal, f);
        p.fx[i] += f.x; p.fy[i] += f.y; p.fz[i] += f.z;
        p.tx[i] += tq.x; p.ty[i] += tq.y; p.tz[i] += tq.z;
        ++s.stats.wall_bridges;
        s.stats.capillary_force_sum_N += f_cap;
      }
    }
  }

  [[nodiscard]] BridgeStats stats() const override {
    BridgeStats sum;
    for (const auto& r : ranges_) {
      sum.pair_bridges += r.stats.pair_bridges;
      sum.wall_bridges += r.stats.wall_bridges;
      sum.capillary_force_sum_N += r.stats.capillary_force_sum_N;
    }
    return sum;
  }

 private:
  struct alignas(64) RangeState {
    explicit RangeState(const BridgeLiquid& l) : lubrication(l), rupture(l.contact_angle_rad) {}
    typename Law::Cache pair_cache, wall_cache;
    Lubrication lubrication;
    Rupture rupture;
    BridgeStats stats;
  };

  /// The bridge's volume v of this step (capillary radius r: the pair's harmonic mean, or the
  /// particle's at a wall; a wall is j = i and gives no water); false when there is none.
  /// Surface water: the bridges of this step were decided by count_bridges. Fixed volume: a bridge
  /// forms at contact and breaks beyond H_cr.
  bool volume(double& v, double sep, double r, RangeState& s, const dem::ParticleArrays& p, std::size_t i,
              std::size_t j, bool pair) const {
    if (liquid_.from_surface_water) {
      if (v <= 0) return false;
      const double share = liquid_.bridged_water_fraction / liquid_.density_kg_per_m3;
      v = share * (p.surface_water_kg[i] / p.bridges[i] + (pair ? p.surface_water_kg[j] / p.bridges[j] : 0.0));
    } else {
      const double v_fixed = liquid_.volume_fraction * (4.0 / 3.0 * M_PI) * r * r * r;
      if ((v <= 0 && sep >= 0) || s.rupture.broken(sep, v_fixed)) v = 0;
      else v = v_fixed;
    }
    if (v <= 0) v = 0;
    return v > 0;
  }

  Law law_;
  mutable std::vector<RangeState> ranges_;
};

}  // namespace kiln::particles::cohesion
