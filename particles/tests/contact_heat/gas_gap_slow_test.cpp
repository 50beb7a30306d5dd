// gas_gap in a transient: wall heating of the packed coke-silo bed analysed with the semi-infinite
// erfc solution, against Zehner-Schluender (label slow: about a minute on a loaded machine).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "contact_heat/packed_bed.hpp"
#include "contact_heat/static_bed.hpp"

namespace kiln::particles::contact_heat {
namespace {

// Transient wall heating of the same bed: the bottom layer jumps to 1 at t = 0, the rest starts
// at 0, each particle warms by its pair heat (explicit Euler at a tenth of the smallest particle time
// constant). For a semi-infinite solid whose surface is held at the step Delta T the heat taken in
// per area is Q/A = 2 Delta T sqrt(k rho c t / pi) (the integral of the erfc profile,
// Carslaw & Jaeger 1959, sec. 2.5), so the slope of Q against sqrt(t) gives
// k_e = pi (dQ/dsqrt(t))^2 / (4 A^2 Delta T^2 (rho c)_bed), read while the heat has not reached
// the top (its temperature rise below 1 %). At kappa = 1000 and 2000 (a prototype of the same
// analysis gave +19 % at kappa = 100: the hot layer is no plane, which the start-up of Q(sqrt t)
// feels most where the gas carries most of the heat).
TEST(GasGap, TransientWallHeatingOfThePackedBedMatchesZehnerSchluender) {
  const CokeBed cb;
  const auto& bed = cb.x;
  const std::size_t n = bed.size();
  const double area = (CokeBed::x1 - CokeBed::x0) * CokeBed::depth;
  const double rho_c_particle = 1.0;  // J/(m3 K) of the solid: any value; time scales with it
  const double capacity = rho_c_particle * 4.0 / 3.0 * M_PI * CokeBed::r * CokeBed::r * CokeBed::r;
  const double rho_c_bed = (1 - cb.eps) * rho_c_particle;  // the gas holds no heat
  for (double kappa : {1000.0, 2000.0}) {
    const auto model = bed_model(kappa);
    StaticBed sb(bed, cb.radii(), cb.domain, *model);
    std::vector<double> t(n, 0.0), q;
    std::vector<char> hot(n, 0), top(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      hot[i] = bed[i].y < cb.y_lo + 0.1 ? 1 : 0;
      top[i] = bed[i].y > cb.y_hi - 0.3 ? 1 : 0;
      if (hot[i]) t[i] = 1.0;
    }
    // The step: explicit Euler is stable below capacity / (sum of a particle's conductances); that
    // sum, from unit temperature spikes on every 50th particle, with a margin of 5.
    double g_max = 0;
    std::vector<double> spike(n, 0.0);
    for (std::size_t i = 0; i < n; i += 50) {
      spike[i] = 1.0;
      sb.heat_W(spike, q);
      g_max = std::max(g_max, -q[i]);
      spike[i] = 0.0;
    }
    const double dt = 0.2 * capacity / g_max;
    double time = 0, absorbed = 0;
    std::vector<double> s_t, s_q;  // sqrt(t) and Q at samples
    for (int step = 0; step < 200000; ++step) {
      sb.heat_W(t, q);
      for (std::size_t i = 0; i < n; ++i)
        if (!hot[i]) {
          t[i] += dt * q[i] / capacity;
          absorbed += dt * q[i];
        }
      time += dt;
      double top_rise = 0, top_count = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (top[i]) top_rise += t[i], top_count += 1;
      if (top_rise / top_count > 0.01) break;
      if (step % 20 == 0 && step > 0) {
        s_t.push_back(std::sqrt(time));
        s_q.push_back(absorbed);
      }
    }
    ASSERT_GT(s_t.size(), 20u);
    // least-squares slope of Q(sqrt t) over the second half of the samples (past the start-up)
    double a = 0, b = 0, aa = 0, ab = 0, m = 0;
    for (std::size_t k = s_t.size() / 2; k < s_t.size(); ++k)
      a += s_t[k], b += s_q[k], aa += s_t[k] * s_t[k], ab += s_t[k] * s_q[k], m += 1;
    const double slope = (m * ab - a * b) / (m * aa - a * a);
    const double ke = M_PI * slope * slope / (4 * area * area * rho_c_bed);  // Delta T = 1, k_g = 1
    const double zs = zehner_schluender(cb.eps, kappa);
    std::printf("[oracle] transient wall heating kappa %g: k_e/k_g %.3f from the erfc solution, Zehner-Schluender "
                "%.3f (%+.1f %%), %zu samples\n", kappa, ke, zs, 100 * (ke / zs - 1), s_t.size());
    EXPECT_NEAR(ke, zs, 0.2 * zs) << kappa;
  }
}

}  // namespace
}  // namespace kiln::particles::contact_heat
