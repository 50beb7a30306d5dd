// gas_gap conduction: the closed form against an independent numerical lens integral over the true
// sphere (and plane) surfaces, the DEM conducting across gaps up to the cut-off and not beyond, and
// the effective conductivity of a random packed bed (cases/coke_silo/bed.csv, settled by the DEM)
// in a stagnant gas against Zehner-Schluender and Batchelor & O'Brien.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "contact_heat/gas_gap.hpp"
#include "contact_heat/static_bed.hpp"
#include "contact_heat/packed_bed.hpp"
#include "kiln/properties/air.hpp"
#include "kiln/scene/scene_error.hpp"
#include "kiln/scene/scene_file.hpp"
#include "runs/coupled_particles.hpp"
#include "runs/dem_scene.hpp"
#include "support/contact_heat_scene.hpp"
#include "support/dem_box_scene.hpp"

namespace kiln::particles::contact_heat {
namespace {

constexpr double lens_ratio = 0.05;  // the model's default

// Radius^2 of the circle where the lens sphere (radius (1 + lens_ratio) R_big about the larger
// centre) cuts the smaller sphere, centres d apart (law of cosines in the triangle of the two
// centres and a point of the circle).
double lens_circle2(double r_big, double r_small, double d) {
  const double lens = (1 + lens_ratio) * r_big;
  const double cos_a = (lens * lens + d * d - r_small * r_small) / (2 * lens * d);
  return lens * lens * (1 - cos_a * cos_a);
}

// k_g \int_0^{r_o} 2 pi r dr / gap(r) by Simpson's rule in ln(r^2) (the integrand peaks where
// r^2 ~ R* g_0, which may be 1e-12 of r_o^2), plus the disc below the first node with gap(0).
template <class Gap>
double lens_integral(double ro2, double k_gas, Gap&& gap) {
  const double u0 = 1e-16 * ro2;
  const int n = 20000;
  const double t0 = std::log(u0), t1 = std::log(ro2), h = (t1 - t0) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double u = std::exp(t0 + i * h);
    const double f = M_PI * u / gap(std::sqrt(u));  // pi du / gap, du = u dt
    sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
  }
  return k_gas * (sum * h / 3 + M_PI * u0 / gap(0.0));
}

// Two spheres: the gap along a line parallel to the axis at distance r, between the true sphere
// surfaces, plus the solid's near-contact term 2 R* / kappa^2 of the model.
TEST(GasGap, ClosedFormMatchesTheLensIntegralOverTheSphereSurfaces) {
  const double kg = 0.026;
  for (const auto& [r1, r2] : {std::pair{1e-3, 1e-3}, std::pair{1e-3, 0.6e-3}}) {
    for (double kappa : {10.0, 100.0, 2000.0}) {
      for (double h_over_cut : {-0.2, 0.0, 1e-4, 1e-2, 0.3, 0.9}) {
        const double cut = lens_ratio * r1, h = h_over_cut * cut, d = r1 + r2 + h;
        const double rs = r1 * r2 / (r1 + r2), floor = 2 * rs / (kappa * kappa);
        const double ro2 = lens_circle2(r1, r2, std::max(d, r1 + r2));
        auto gap = [&](double r) {
          return std::max(h, 0.0) + (r1 - std::sqrt(r1 * r1 - r * r)) + (r2 - std::sqrt(r2 * r2 - r * r)) + floor;
        };
        const double expected = lens_integral(ro2, kg, gap);
        const double model = gas_gap_conductance(rs, h, lens_disc_radius2(r1, r2, d, lens_ratio), kg, kappa * kg, 0);
        EXPECT_NEAR(model, expected, 1e-2 * expected) << r2 << " " << kappa << " " << h_over_cut;
      }
    }
  }
  EXPECT_EQ(lens_disc_radius2(1e-3, 1e-3, 2e-3 + 1.0001 * lens_ratio * 1e-3, lens_ratio), 0.0);  // beyond the cut-off
}

TEST(GasGap, ClosedFormMatchesTheLensIntegralAgainstAPlane) {
  const double kg = 0.026, r = 1e-3;
  for (double kappa : {10.0, 2000.0})
    for (double h_over_cut : {0.0, 1e-3, 0.5}) {
      const double h = h_over_cut * lens_ratio * r, lens = (1 + lens_ratio) * r;
      const double ro2 = lens * lens - (r + h) * (r + h), floor = 2 * r / (kappa * kappa);
      const double expected = lens_integral(ro2, kg, [&](double x) { return h + r - std::sqrt(r * r - x * x) + floor; });
      const double model = gas_gap_conductance(r, h, lens_disc_radius2_wall(r, r + h, lens_ratio), kg, kappa * kg, 0);
      EXPECT_NEAR(model, expected, 1e-2 * expected) << kappa << " " << h_over_cut;
    }
}

std::string gas_gap_scene(const std::string& walls = "") {
  return particles::testing::contact_heat_scene("model = \"gas_gap\"\ngas_conductivity_W_per_mK = 0.025", 10.0, 800.0,
                                                "0.0001", walls);
}

// In the DEM: a pair apart by 0.8 of the cut-off exchanges the lens heat, one beyond it none, and
// the heat a sphere near a hot plane receives is what the wall books.
TEST(GasGap, TheDemConductsAcrossGapsUpToTheCutOff) {
  const double r = 1e-3, kg = 0.025, ks = 10.0, cut = lens_ratio * r;
  auto d = dem::build_dem_scene(SceneFile::parse(gas_gap_scene(testing::hot_floor(400, ks)), "gap.toml"));
  auto& sys = *d.system;
  sys.set_threads(1);
  const double z = 10 * r;  // far from the floor
  sys.add({{0, 0, z}, {}, {}, r, 1e-5, 300.0});
  sys.add({{2 * r + 0.8 * cut, 0, z}, {}, {}, r, 1e-5, 350.0});
  sys.add({{-2 * r - 1.05 * cut - 1e-5, 0, z}, {}, {}, r, 1e-5, 400.0});  // beyond the cut-off from 0
  sys.add({{5 * r, 0, r + 0.5 * cut}, {}, {}, r, 1e-5, 300.0});            // above the hot floor
  sys.step();
  const double dt = sys.settings().time_step_s;
  const auto q = sys.take_heat_W(dt);
  const double h = 0.8 * cut, d01 = 2 * r + h;
  const double expected_pair =
      lens_integral(lens_circle2(r, r, d01), kg, [&](double x) {
        return h + 2 * (r - std::sqrt(r * r - x * x)) + r / ((ks / kg) * (ks / kg));
      }) * 50.0;
  EXPECT_NEAR(q[0], expected_pair, 1e-2 * expected_pair);
  EXPECT_NEAR(q[1], -expected_pair, 1e-2 * expected_pair);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_GT(q[3], 0.0);
  EXPECT_NEAR(sys.wall_heat_out_J()[0], q[3] * dt, 1e-12 * q[3] * dt);
  std::printf("[oracle] gas gap pair at 0.8 cut-off: %.6g W, lens integral %.6g W\n", q[0], expected_pair);
}

// Steady heat flow through the bed between a hot and a cold layer of particles (the "walls", held at
// 1 and 0): the interior temperature gradient and the heat through the bed give
// k_e = Q / (A |dT/dy|); the steady state is solved by conjugate gradients on the model's own pair
// heat (linear in the temperatures at a constant gas conductivity).
TEST(GasGap, PackedBedConductivityMatchesZehnerSchluenderAndBatchelorOBrien) {
  const CokeBed cb;
  const auto& bed = cb.x;
  const double y_lo = cb.y_lo, y_hi = cb.y_hi, b_lo = cb.b_lo, b_hi = cb.b_hi, eps = cb.eps;
  const double x0 = CokeBed::x0, x1 = CokeBed::x1, depth = CokeBed::depth;
  const auto radius = cb.radii();
  const auto& domain = cb.domain;
  std::vector<char> fixed(bed.size(), 0);
  for (std::size_t i = 0; i < bed.size(); ++i) fixed[i] = (bed[i].y < y_lo + 0.1 || bed[i].y > y_hi - 0.1) ? 1 : 0;

  for (double kappa : {10.0, 100.0, 1000.0, 2000.0}) {
    const auto model = bed_model(kappa);
    StaticBed sb(bed, radius, domain, *model);
    const std::size_t n = bed.size();
    std::vector<double> t(n, 0.0), q;
    for (std::size_t i = 0; i < n; ++i) t[i] = fixed[i] && bed[i].y < y_lo + 0.1 ? 1.0 : 0.0;
    // CG on the free particles: A x = b with A x = -heat(x) (x zero on fixed ones), b = heat(t_fixed).
    auto apply = [&](const std::vector<double>& x, std::vector<double>& out) {
      sb.heat_W(x, out);
      for (std::size_t i = 0; i < n; ++i) out[i] = fixed[i] ? 0.0 : -out[i];
    };
    sb.heat_W(t, q);
    std::vector<double> b(n), x(n, 0.0), res(n), p(n), ap(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = fixed[i] ? 0.0 : q[i];
    res = b;
    p = res;
    double rr = 0, bb = 0;
    for (std::size_t i = 0; i < n; ++i) rr += res[i] * res[i];
    bb = rr;
    int it = 0;
    for (; it < 20000 && rr > 1e-24 * bb; ++it) {
      apply(p, ap);
      double pap = 0;
      for (std::size_t i = 0; i < n; ++i) pap += p[i] * ap[i];
      const double alpha = rr / pap;
      double rr_new = 0;
      for (std::size_t i = 0; i < n; ++i) {
        x[i] += alpha * p[i];
        res[i] -= alpha * ap[i];
        rr_new += res[i] * res[i];
      }
      for (std::size_t i = 0; i < n; ++i) p[i] = res[i] + rr_new / rr * p[i];
      rr = rr_new;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (!fixed[i]) t[i] = x[i];
    sb.heat_W(t, q);
    double into_cold = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (fixed[i] && bed[i].y > y_hi - 0.1) into_cold += q[i];
    // least-squares slope of T(y) over the free particles of the interior
    double sy = 0, st = 0, syy = 0, syt = 0, cnt = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i] || bed[i].y < b_lo || bed[i].y > b_hi) continue;
      sy += bed[i].y, st += t[i], syy += bed[i].y * bed[i].y, syt += bed[i].y * t[i], cnt += 1;
    }
    const double slope = (cnt * syt - sy * st) / (cnt * syy - sy * sy);
    const double ke = into_cold / ((x1 - x0) * depth) / -slope;  // k_g = 1
    const double zs = zehner_schluender(eps, kappa), bo = 4 * std::log(kappa) - 11;
    std::printf("[oracle] packed bed eps %.3f kappa %g: k_e/k_g %.3f, Zehner-Schluender %.3f (%+.1f %%), "
                "Batchelor-O'Brien %.3f (%+.1f %%); %zu pairs, CG %d iterations\n",
                eps, kappa, ke, zs, 100 * (ke / zs - 1), bo, 100 * (ke / bo - 1), sb.listed_pairs(), it);
    EXPECT_NEAR(ke, zs, 0.2 * zs) << kappa;
    if (kappa >= 1000) {  // B&O's asymptote holds for kappa >> 1
      EXPECT_NEAR(ke, bo, 0.2 * bo) << kappa;
    }
  }
}

}  // namespace
}  // namespace kiln::particles::contact_heat

namespace kiln::particles {
namespace {

std::string fixed_bed_scene(const std::string& heat) {
  return R"(
[run]
mode = "coupled"
end_time_s = 1.0
window_s = 0.5
[particles]
count = 3
diameter_m = 0.002
temperature_K = 300.0
positions_m = [0, 0, 0, 0.00203, 0, 0, 0.006, 0, 0]
[material]
dry_density_kg_per_m3 = 1000.0
solid_heat_capacity_J_per_kgK = 850.0
solid_conductivity_W_per_mK = 1.0
[heat_transfer]
model = "ranz_marshall"
[contact_heat]
)" + heat;
}

// A bed at fixed positions: the static list finds the pair 30 um apart (cut-off 50 um) and not the
// third particle; the heat is the closed form's at the gas temperature each particle sees (air at
// the mean of the two), and it is exactly antisymmetric.
TEST(FixedBedContactHeat, StaticListConductsThroughTheGasItSees) {
  const auto scene = SceneFile::parse(fixed_bed_scene("model = \"gas_gap\"\n"), "fixed.toml");
  auto bed = CoupledParticles::from_scene(scene);
  ASSERT_TRUE(bed.has_static_heat());
  std::vector<double> q;
  const std::vector<double> gas_K{500.0, 600.0, 700.0};
  bed.static_heat_W(gas_K, q);
  EXPECT_EQ(q[0] + q[1], 0.0);  // equal temperatures: no heat at all
  EXPECT_EQ(q[0], 0.0);
  // a temperature difference: heat particle 1 alone for a window (no gas: no convection)
  const std::vector<double> heat{0.0, 0.1, 0.0};
  bed.thermal->advance(0.0, 1.0, {}, heat);
  const double t0 = bed.thermal->temperature_K()[0], t1 = bed.thermal->temperature_K()[1];
  ASSERT_GT(t1 - t0, 10.0);
  bed.static_heat_W(gas_K, q);
  const double r = 1e-3, h = 0.00203 - 2 * r;
  const double g = contact_heat::gas_gap_conductance(r / 2, h, contact_heat::lens_disc_radius2(r, r, 2 * r + h, 0.05),
                                                     air::conductivity(550.0), 1.0, 0.0);
  EXPECT_NEAR(q[0], g * (t1 - t0), 1e-12 * g * (t1 - t0));
  EXPECT_EQ(q[1], -q[0]);
  EXPECT_EQ(q[2], 0.0);
}

TEST(FixedBedContactHeat, ModelsThatNeedAContactForceAreRefused) {
  for (const std::string heat : {"model = \"chaudhuri\"\nyoungs_modulus_Pa = 1e7\npoisson_ratio = 0.3\n",
                                 "model = \"gas_gap\"\nsolid_contact = \"chaudhuri\"\nyoungs_modulus_Pa = 1e7\npoisson_ratio = 0.3\n"}) {
    const auto scene = SceneFile::parse(fixed_bed_scene(heat), "fixed.toml");
    try {
      (void)CoupledParticles::from_scene(scene);
      ADD_FAILURE() << heat;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("no contact force"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace kiln::particles
