#pragma once
// The loops every contact model shares: geometry, tangential spring, Coulomb limit, rolling
// resistance and force/torque accumulation. A model supplies only its normal law (and, for Walton,
// its own friction limit) as a small struct `Law` with
//   static constexpr int stride;                                       // history doubles per contact
//   NormalForce normal(double delta, double vn, double r_eff, double m_eff, double* hist) const;
//   void limit(Vec3& ft, Vec3& spring, const Vec3& vt, const NormalForce& nf, double* hist, double mu) const;
//                                                 // optional: the Coulomb limit when absent
// which the compiler inlines into these loops (one virtual call per list and step, none per pair),
// and derives from LawContact<Law> (below) with its constructor and time scales.
#include <algorithm>
#include <cmath>

#include "contact/contact_keys.hpp"
#include "contact/contact_model.hpp"

namespace kiln::particles::contact {

/// Resolves one contact: `n` points from the partner (or wall) to the particle, `vc` is the
/// particle's velocity relative to the partner at the contact point. Returns the force on the
/// particle; updates the tangential spring in hist[0..2].
template <class Law>
inline Vec3 resolve(const Law& law, double mu, const Vec3& n, double delta, const Vec3& vc, double r_eff,
                    double m_eff, double dt, double* hist, double& fn_elastic) {
  const double vn = dem::dot(vc, n);
  const Vec3 vt = vc - vn * n;
  const NormalForce nf = law.normal(delta, vn, r_eff, m_eff, hist);
  Vec3 s{hist[0], hist[1], hist[2]};
  s -= dem::dot(s, n) * n;  // keep the spring in the current tangent plane (Cundall & Strack 1979)
  s += dt * vt;
  Vec3 ft = (-nf.kt) * s - nf.gt * vt;
  if constexpr (requires { law.limit(ft, s, vt, nf, hist, mu); })
    law.limit(ft, s, vt, nf, hist, mu);
  else
    coulomb_limit(mu, ft, s, vt, nf);
  hist[0] = s.x; hist[1] = s.y; hist[2] = s.z;
  fn_elastic = nf.elastic;
  return nf.total * n + ft;
}

/// Particle-particle loop over owner range `q` of the half list (ranges are balanced by pair count
/// at each rebuild; ForceBuffers::split). Range 0 adds into the particle arrays, range q > 0 into
/// buffer q-1; DemSystem adds the buffers slot by slot in range order, so every sum has a fixed
/// order for a fixed number of ranges, whichever thread runs which range.
template <class Law>
void pair_loop(const Law& law, const Friction& fr, dem::PairContext& c, int q) {
  auto& p = c.p;
  auto& L = c.pairs;
  const auto stride = static_cast<std::size_t>(Law::stride);
  const auto owners = static_cast<std::int64_t>(L.owners());
  const auto& split = c.buffers.split;
  const int t = q;
  const bool keep_fn = L.keep_normal_force;
  const dem::PairForceHook* hook = c.hook;
  double *fx = p.fx.data(), *fy = p.fy.data(), *fz = p.fz.data();
  double *tx = p.tx.data(), *ty = p.ty.data(), *tz = p.tz.data();
  dem::ForceBuffers::Buffer* buf = nullptr;
  if (t > 0) {
    buf = &c.buffers.extra[static_cast<std::size_t>(t - 1)];
    fx = buf->fx.data(); fy = buf->fy.data(); fz = buf->fz.data();
    tx = buf->tx.data(); ty = buf->ty.data(); tz = buf->tz.data();
  }
  std::int64_t lo = owners, hi = -1;
  const std::int64_t b = split[static_cast<std::size_t>(t)], e = split[static_cast<std::size_t>(t) + 1];
  const bool periodic = c.domain.any_periodic();
  for (std::int64_t i = b; i < e; ++i) {
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], ri = p.radius[i], mi = p.mass[i];
    const Vec3 vi = p.velocity(static_cast<std::size_t>(i)), wi = p.omega(static_cast<std::size_t>(i));
    Vec3 fi{}, ti{};
    bool touched = false;
    for (std::int32_t k = L.offset[i]; k < L.offset[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const std::int32_t j = L.partner[kk];
      double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
      if (periodic && L.image[kk] != dem::Domain::no_image) {
        const Vec3 sh = c.domain.image_shift(L.image[kk]);
        dx -= sh.x; dy -= sh.y; dz -= sh.z;
      }
      const double rj = p.radius[j], rsum = ri + rj, r2 = dx * dx + dy * dy + dz * dz;
      double* hist = &L.history[kk * stride];
      const bool apart = r2 >= rsum * rsum;
      if (apart) {
        for (std::size_t h = 0; h < stride; ++h) hist[h] = 0.0;
        if (keep_fn) L.normal_force[kk] = 0.0;
        if (!hook || L.bridge[kk] <= 0) continue;  // a liquid bridge may hold a separated pair
      }
      const double inv_r = 1.0 / std::sqrt(r2), d = r2 * inv_r;
      const Vec3 n{dx * inv_r, dy * inv_r, dz * inv_r};
      // Lever arms to the contact point, split in proportion to the radii so that they add up to the
      // centre distance: the pair then conserves angular momentum exactly.
      const double arm_i = ri * d / rsum, arm_j = rj * d / rsum;
      const Vec3 vj = p.velocity(static_cast<std::size_t>(j)), wj = p.omega(static_cast<std::size_t>(j));
      const Vec3 vc = vi - vj - dem::cross(arm_i * wi + arm_j * wj, n);
      const double mj = p.mass[j], msum = mi + mj;
      const double inv = 1.0 / (rsum * msum);  // one division for R* and m*
      const double r_eff = ri * rj * msum * inv, m_eff = mi * mj * rsum * inv;
      double fn_el = 0;
      Vec3 f{};
      if (!apart) f = resolve(law, fr.sliding, n, rsum - d, vc, r_eff, m_eff, c.dt, hist, fn_el);
      if (hook) f += hook->pair_force(p, L, {static_cast<std::size_t>(i), static_cast<std::size_t>(j), kk, n, d, vc, t});
      const Vec3 nxf = dem::cross(n, f);
      Vec3 tqi = (-arm_i) * nxf, tqj = (-arm_j) * nxf;
      if (fr.rolling > 0 && !apart) {  // rotary-drum seed eq. 17/19: mu_r Fn R* along the relative spin
        const Vec3 wr = wi - wj;
        const double wm2 = dem::dot(wr, wr);
        if (wm2 > 0) {
          const Vec3 tr = (fr.rolling * fn_el * r_eff / std::sqrt(wm2)) * wr;
          tqi -= tr;
          tqj += tr;
        }
      }
      if (keep_fn) L.normal_force[kk] = fn_el;
      fi += f;
      ti += tqi;
      fx[j] -= f.x; fy[j] -= f.y; fz[j] -= f.z;
      tx[j] += tqj.x; ty[j] += tqj.y; tz[j] += tqj.z;
      lo = std::min<std::int64_t>(lo, j);
      hi = std::max<std::int64_t>(hi, j);
      touched = true;
    }
    if (touched) {
      fx[i] += fi.x; fy[i] += fi.y; fz[i] += fi.z;
      tx[i] += ti.x; ty[i] += ti.y; tz[i] += ti.z;
      lo = std::min(lo, i);
      hi = std::max(hi, i);
    }
  }
  if (buf) { buf->lo = lo; buf->hi = hi; }
}

/// Particle-wall loop over slots [s0, s1): each slot owns its wall candidates, so disjoint slot
/// ranges may run at once.
template <class Law>
void wall_loop(const Law& law, const Friction& fr, dem::WallContext& c, std::int64_t s0, std::int64_t s1) {
  auto& p = c.p;
  auto& W = c.walls;
  const auto stride = static_cast<std::size_t>(Law::stride);
  const bool keep_fn = W.keep_normal_force;
  for (std::int64_t i = s0; i < s1; ++i) {
    for (std::int32_t k = W.offset[i]; k < W.offset[i + 1]; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const dem::WallContactPoint& g = c.geometry[kk];
      double* hist = &W.history[kk * stride];
      const double ri = p.radius[i];
      if (!g.touching || g.distance >= ri) {
        for (std::size_t h = 0; h < stride; ++h) hist[h] = 0.0;
        if (keep_fn) W.normal_force[kk] = 0.0;
        continue;
      }
      const auto s = static_cast<std::size_t>(i);
      const Vec3 wi = p.omega(s);
      const double arm = g.distance;  // centre to the contact point on the wall surface
      const Vec3 vc = p.velocity(s) - dem::cross(arm * wi, g.normal) - g.wall_velocity;
      double fn_el = 0;
      const Vec3 f = resolve(law, fr.sliding, g.normal, ri - g.distance, vc, ri, p.mass[s], c.dt, hist, fn_el);
      Vec3 tq = (-arm) * dem::cross(g.normal, f);
      if (fr.rolling > 0) {
        const Vec3 wr = wi - g.wall_omega;
        const double wm2 = dem::dot(wr, wr);
        if (wm2 > 0) tq -= (fr.rolling * fn_el * ri / std::sqrt(wm2)) * wr;
      }
      if (keep_fn) W.normal_force[kk] = fn_el;
      p.fx[s] += f.x; p.fy[s] += f.y; p.fz[s] += f.z;
      p.tx[s] += tq.x; p.ty[s] += tq.y; p.tz[s] += tq.z;
    }
  }
}

/// The ContactModel of a normal law: the particle and wall loops over its pair and wall parameters.
/// A model sets pair_, wall_ and friction_ in its constructor and gives its time scales.
template <class Law>
class LawContact : public ContactModel {
 public:
  [[nodiscard]] int history_stride() const override { return Law::stride; }
  void pair_forces(dem::PairContext& c, int range) const override { pair_loop(pair_, friction_.particles, c, range); }
  void wall_forces(dem::WallContext& c, std::int64_t s0, std::int64_t s1) const override {
    wall_loop(wall_, friction_.walls, c, s0, s1);
  }

 protected:
  Law pair_, wall_;
  FrictionPair friction_;
};

}  // namespace kiln::particles::contact
