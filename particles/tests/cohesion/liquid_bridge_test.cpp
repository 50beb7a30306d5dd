// Liquid bridges through the DEM: the capillary force of Mikami et al. (seed eq. 10-16) and of
// Willett et al. 2000 over separation and volume, the rupture distance (eq. 19), the viscous forces
// against the lubrication limits, and the work of pulling a pair apart against the integral of the
// force law. Every oracle is written from the papers in cohesion_test_support.hpp or below.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string_view>
#include <fmt/format.h>

#include "cohesion_test_support.hpp"

namespace kiln::particles::dem {
namespace {

using testing::BridgedPair;

constexpr double kGamma = 0.0728, kTheta = 30.0 * M_PI / 180.0, kR = 1e-3;

std::string mikami(double percent, double viscosity = 0, double theta = kTheta) {
  return fmt::format("model = \"liquid_bridge_mikami\"\nliquid = \"fixed\"\nliquid_volume_percent = {}\n"
                     "contact_angle_rad = {}\nliquid_viscosity_Pa_s = {}\nsurface_tension_N_per_m = {}",
                     percent, theta, viscosity, kGamma);
}

TEST(LiquidBridge, MikamiPairForceOverSeparationAndVolume) {
  double worst = 0;
  for (double percent : {0.01, 0.1, 0.3, 1.0}) {
    const double V = testing::volume_of_percent(percent, kR);
    const double h_cr = testing::rupture_paper(V, kTheta);
    for (double frac : {0.0, 0.05, 0.2, 0.5, 0.9}) {
      BridgedPair pair(mikami(percent), kR, kR);
      pair.place(frac * h_cr);
      const double oracle = testing::mikami_paper(kR, std::max(pair.separation(), 0.0), V, kGamma, kTheta, false);
      EXPECT_NEAR(pair.attraction(), oracle, 1e-9 * oracle) << percent << " % at H/H_cr " << frac;
      worst = std::max(worst, std::abs(pair.attraction() / oracle - 1));
    }
  }
  std::printf("[oracle] Mikami pair force, 4 volumes x 5 separations: worst rel. error %.1e\n", worst);
}

TEST(LiquidBridge, MikamiWallForceUsesTheWallCoefficients) {
  const double percent = 0.3, V = testing::volume_of_percent(percent, kR);
  DemSystem dem(testing::settings(1e-9), testing::soft_contact(), testing::floor_at(0.0));
  dem.set_threads(1);
  dem.set_cohesion(testing::cohesion_model(mikami(percent)));
  dem.add({{0, 0, kR - 1e-12}, {}, {}, kR, 1.0});
  dem.step();
  for (double frac : {0.0, 0.1, 0.4, 0.8}) {
    const double h = frac * testing::rupture_paper(V, kTheta);
    dem.set_position(0, {0, 0, kR + h});
    dem.set_velocity(0, {});
    dem.step();
    const double sep = std::max(dem.position(0).z - kR, 0.0);
    const double oracle = testing::mikami_paper(kR, sep, V, kGamma, kTheta, true);
    EXPECT_NEAR(-dem.force(0).z, oracle, 1e-9 * oracle) << frac;
  }
}

// Pulled apart at a constant speed: the bridge holds until the separation passes H_cr (eq. 19), and
// the work of separation is the integral of eq. 10 from contact to H_cr.
TEST(LiquidBridge, RuptureDistanceAndWorkOfSeparation) {
  for (double percent : {0.05, 0.3}) {
    const double V = testing::volume_of_percent(percent, kR), h_cr = testing::rupture_paper(V, kTheta);
    const double speed = 1e-2, dt = 2e-7;  // 2e-9 m per step
    BridgedPair pair(mikami(percent), kR, kR, dt, 10.0);
    pair.place(0.0, {-0.5 * speed, 0, 0}, {0.5 * speed, 0, 0});
    double work = 0, last_bridged = 0, first_free = -1;
    for (int k = 0; k < 2000000 && first_free < 0; ++k) {
      const double f0 = pair.attraction(), s0 = pair.separation();  // trapezoid over the separation
      pair.dem.step();
      work += 0.5 * (f0 + pair.attraction()) * (pair.separation() - s0);
      if (pair.attraction() > 0) last_bridged = pair.separation();
      else first_free = pair.separation();
    }
    ASSERT_GT(first_free, 0) << "the bridge never ruptured";
    const double step = speed * dt;
    EXPECT_LE(last_bridged, h_cr);
    EXPECT_GE(first_free, h_cr - step);
    EXPECT_NEAR(first_free, h_cr, 2 * step);
    // Simpson's rule over [0, H_cr] with 20000 intervals
    const int n = 20000;
    double integral = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      integral += w * testing::mikami_paper(kR, h_cr * i / n, V, kGamma, kTheta, false);
    }
    integral *= h_cr / n / 3;
    std::printf("[oracle] %.2f %%: rupture at %.6e m (eq. 19: %.6e m), work %.6e J (integral %.6e J, rel. %.1e)\n",
                percent, first_free, h_cr, work, integral, work / integral - 1);
    EXPECT_NEAR(work, integral, 2e-3 * integral);
  }
}

std::string willett(double percent, double theta) {
  return fmt::format("model = \"liquid_bridge_willett\"\nliquid = \"fixed\"\nliquid_volume_percent = {}\n"
                     "contact_angle_rad = {}\nliquid_viscosity_Pa_s = 0\nsurface_tension_N_per_m = {}",
                     percent, theta, kGamma);
}

// Willett et al. 2000 closed form, written from the paper: F = 2 pi R gamma cos(theta) /
// (1 + 2.1 S+ + 10 S+^2), S+ = (S/2) sqrt(R/V), R = 2 R1 R2 / (R1 + R2) for unequal spheres.
double willett_paper(double r1, double r2, double S, double V, double theta) {
  const double R = 2 * r1 * r2 / (r1 + r2), s = 0.5 * S * std::sqrt(R / V);
  return 2 * M_PI * R * kGamma * std::cos(theta) / (1 + 2.1 * s + 10 * s * s);
}

TEST(LiquidBridge, WillettEqualAndUnequalSpheres) {
  for (double r1 : {kR, 2 * kR}) {
    const double R = 2 * kR * r1 / (kR + r1);
    for (double theta : {0.0, kTheta}) {
      const double percent = 0.05, V = testing::volume_of_percent(percent, R);
      // at contact: the small-volume limit 2 pi R gamma cos(theta) (Derjaguin for unequal spheres)
      BridgedPair touching(willett(percent, theta), kR, r1);
      touching.place(0.0);
      const double limit = 2 * M_PI * R * kGamma * std::cos(theta);
      EXPECT_NEAR(touching.attraction(), limit, 1e-9 * limit) << r1 << " " << theta;
      for (double frac : {0.1, 0.5, 0.9}) {
        BridgedPair pair(willett(percent, theta), kR, r1);
        pair.place(frac * testing::rupture_paper(V, theta));
        const double oracle = willett_paper(kR, r1, pair.separation(), V, theta);
        EXPECT_NEAR(pair.attraction(), oracle, 1e-9 * oracle);
        EXPECT_LT(pair.attraction(), limit);
      }
    }
  }
}

// Lubrication: two equal spheres approaching at v across a gap s feel (3/2) pi mu R^2 v / s (the
// Reynolds limit, Jeffrey 1982 leading term = 6 pi mu R*^2 v / s with R* = R/2); a sphere and a
// plane 6 pi mu R^2 v / s (Brenner 1961); a sphere sliding along a plane without rotation
// 6 pi mu R v (8/15 ln(R/s) + 0.9588) (Goldman, Cox & Brenner 1967).
TEST(LiquidBridge, ViscousForcesAgainstLubricationLimits) {
  const double mu = 0.05, v = 1e-3;
  const std::string body = fmt::format(
      "model = \"liquid_bridge_mikami\"\nliquid = \"fixed\"\nliquid_volume_percent = 1\nliquid_viscosity_Pa_s = {}\n"
      "surface_tension_N_per_m = 1e-12\nmin_separation_ratio = 1e-4",
      mu);
  for (double s_over_r : {0.005, 0.02}) {
    const double s = s_over_r * kR;
    BridgedPair pair(body, kR, kR, 1e-9, 1e3);
    pair.place(s, {0.5 * v, 0, 0}, {-0.5 * v, 0, 0});
    const double reynolds = 1.5 * M_PI * mu * kR * kR * v / pair.separation();
    EXPECT_NEAR(-pair.dem.force(0).x, reynolds, 1e-6 * reynolds) << s_over_r;

    DemSystem dem(testing::settings(1e-9), testing::soft_contact(), testing::floor_at(0.0));
    dem.set_threads(1);
    dem.set_cohesion(testing::cohesion_model(body));
    dem.add({{0, 0, kR - 1e-12}, {}, {}, kR, 1e3});
    dem.step();
    dem.set_position(0, {0, 0, kR + s});
    dem.set_velocity(0, {v, 0, -v});  // sliding along x, approaching the floor
    dem.step();
    const double gap = dem.position(0).z - kR;
    const double brenner = 6 * M_PI * mu * kR * kR * v / gap;
    const double goldman = 6 * M_PI * mu * kR * v * (8.0 / 15.0 * std::log(kR / gap) + 0.9588);
    EXPECT_NEAR(dem.force(0).z, brenner, 1e-6 * brenner);
    EXPECT_NEAR(-dem.force(0).x, goldman, 1e-6 * goldman);
    std::printf("[oracle] s/R = %.3f: pair %.6e N (Reynolds %.6e), wall normal %.6e N (Brenner %.6e), "
                "tangential %.6e N (Goldman-Cox-Brenner %.6e)\n",
                s_over_r, -pair.dem.force(0).x, reynolds, dem.force(0).z, brenner, -dem.force(0).x, goldman);
  }
}

TEST(LiquidBridge, EveryCohesionModelBuildsFromItsExample) {
  std::set<std::string_view> names;
  for (const auto& r : cohesion::cohesion_models()) {
    EXPECT_TRUE(names.insert(r.name).second) << "duplicate " << r.name;
    EXPECT_FALSE(r.reference.empty()) << r.name;
    EXPECT_NE(testing::cohesion_model(std::string(r.example)), nullptr) << r.name;
  }
}

TEST(LiquidBridge, NoBridgeFormsWithoutContact) {
  BridgedPair pair(mikami(0.3), kR, kR);
  const double h_cr = testing::rupture_paper(testing::volume_of_percent(0.3, kR), kTheta);
  pair.place(2 * h_cr);  // ruptured
  EXPECT_EQ(pair.attraction(), 0.0);
  pair.place(0.5 * h_cr);  // back within H_cr but not touching: no new bridge
  EXPECT_EQ(pair.attraction(), 0.0);
  EXPECT_EQ(pair.dem.bridge_stats().pair_bridges, 0);
}

}  // namespace
}  // namespace kiln::particles::dem
