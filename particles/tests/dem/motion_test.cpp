// Sliding, rolling and rolling resistance of one sphere on a plane; energy and momentum of many
// colliding spheres. Oracles: rigid-body mechanics of a sphere (I = 2/5 m r^2) and Hertz theory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "contact/hertz_mindlin.hpp"
#include "dem/dem_test_support.hpp"

namespace kiln::particles::dem {
namespace {

constexpr double kR = 5e-3, kRho = 2500, kG = 9.81;

std::string hertz(double mu, double mu_roll = 0.0, double e = 0.3) {
  return "model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e7\npoisson_ratio = 0.3\nrestitution = " +
         std::to_string(e) + "\nfriction = " + std::to_string(mu) + "\nrolling_friction = " + std::to_string(mu_roll);
}

// Static Hertz overlap of a sphere pressed on a wall of the same material by force f.
double resting_overlap(double f) {
  const double e_star = contact::effective_modulus(1e7, 0.3, 1e7, 0.3);
  return std::pow(3.0 * f / (4.0 * e_star * std::sqrt(kR)), 2.0 / 3.0);
}

// A sphere on the plane z = 0 under gravity tilted by theta about y: the plane acts as an incline.
// Returns the acceleration along the slope between t = 0.05 s and t = 0.25 s.
double incline_acceleration(double theta, double mu) {
  const Vec3 g{kG * std::sin(theta), 0, -kG * std::cos(theta)};
  DemSystem dem(testing::settings(1e-5, g), testing::contact_model(hertz(mu)), testing::floor_at(0.0));
  dem.set_threads(1);
  const double m = testing::sphere_mass(kR, kRho);
  dem.add({{0, 0, kR - resting_overlap(m * kG * std::cos(theta))}, {}, {}, kR, m});
  double v1 = 0;
  for (int k = 1; k <= 25000; ++k) {
    dem.step();
    if (k == 5000) v1 = dem.velocity(0).x;
  }
  const double a = (dem.velocity(0).x - v1) / 0.2;
  std::printf("[oracle] incline theta %.0f deg mu %.2f: a = %.6f m/s2\n", theta * 180 / M_PI, mu, a);
  return a;
}

TEST(Incline, RollsWithFiveSeventhsGSinThetaWhenFrictionSuffices) {
  const double theta = 20.0 * M_PI / 180.0;  // rolls without slip while mu >= (2/7) tan(theta) = 0.104
  const double expected = 5.0 / 7.0 * kG * std::sin(theta);  // solid sphere rolling down an incline
  EXPECT_NEAR(incline_acceleration(theta, 0.5), expected, 5e-3 * expected);
}

TEST(Incline, SlidesWithCoulombFrictionWhenFrictionIsTooLow) {
  const double theta = 30.0 * M_PI / 180.0, mu = 0.1;  // (2/7) tan(30 deg) = 0.165 > mu: slides
  const double expected = kG * (std::sin(theta) - mu * std::cos(theta));
  EXPECT_NEAR(incline_acceleration(theta, mu), expected, 5e-3 * expected);
}

// A sphere rolling at v0 on a flat floor against the constant directional torque mu_r m g r:
// energy balance (m + I/r^2) v dv = -mu_r m g r (v/r) dt gives a = (5/7) mu_r g, so it stops after
// s = 7 v0^2 / (10 mu_r g).
TEST(RollingResistance, StopsAtTheDistanceTheConstantTorqueGives) {
  const double mu_r = 0.05, v0 = 0.3;
  DemSystem dem(testing::settings(1e-5, {0, 0, -kG}), testing::contact_model(hertz(0.5, mu_r)), testing::floor_at(0.0));
  dem.set_threads(1);
  const double m = testing::sphere_mass(kR, kRho);
  dem.add({{0, 0, kR - resting_overlap(m * kG)}, {v0, 0, 0}, {0, v0 / kR, 0}, kR, m});
  const double expected = 7.0 * v0 * v0 / (10.0 * mu_r * kG);
  double travelled = -1;
  for (int k = 0; k < 200000 && travelled < 0; ++k) {
    dem.step();
    if (dem.velocity(0).x <= 0) travelled = dem.position(0).x;
  }
  std::printf("[oracle] rolling resistance: stop at %.6f m, expected %.6f m\n", travelled, expected);
  EXPECT_NEAR(travelled, expected, 1e-2 * expected);
}

// Hertz elastic energy of a pair at overlap delta: U = 8/15 E* sqrt(R*) delta^(5/2) (the integral
// of rotary-drum seed eq. 7).
double hertz_energy(double e_star, double r_eff, double delta) {
  return 8.0 / 15.0 * e_star * std::sqrt(r_eff) * std::pow(delta, 2.5);
}

// 27 spheres in a fully periodic box, elastic (e = 1) and frictionless: kinetic plus Hertz elastic
// energy stays constant. Bound: 2e-4 relative over 1e5 steps with dt = contact time / 50
// (velocity Verlet is symplectic: the error oscillates, it does not drift).
TEST(Conservation, EnergyWithoutDampingOrFrictionOver1e5Steps) {
  const double r = 1e-3, box = 8e-3, e_star = contact::effective_modulus(1e8, 0.3, 1e8, 0.3);
  DemSettings s = testing::settings(2e-6);
  s.skin_m = 2e-4;
  s.domain.periodic = {true, true, true};
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {box, box, box};
  DemSystem dem(s, testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\npoisson_ratio = 0.3\n"
                                          "restitution = 1.0\nfriction = 0.0"));
  dem.set_threads(1);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> v(0.0, 0.1);
  const double m = testing::sphere_mass(r, 2500);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        dem.add({{(i + 0.5) * box / 3, (j + 0.5) * box / 3, (k + 0.5) * box / 3}, {v(rng), v(rng), v(rng)}, {}, r, m});
  auto energy = [&] {
    double u = 0;
    for (std::size_t a = 0; a < dem.size(); ++a)
      for (std::size_t b = a + 1; b < dem.size(); ++b) {
        Vec3 d = dem.position(a) - dem.position(b);
        d.x -= box * std::round(d.x / box); d.y -= box * std::round(d.y / box); d.z -= box * std::round(d.z / box);
        const double delta = 2 * r - norm(d);
        if (delta > 0) u += hertz_energy(e_star, 0.5 * r, delta);
      }
    return dem.kinetic_energy_J() + u;
  };
  const double e0 = energy();
  double worst = 0;
  for (int k = 1; k <= 100000; ++k) {
    dem.step();
    if (k % 500 == 0) worst = std::max(worst, std::abs(energy() - e0) / e0);
  }
  std::printf("[oracle] energy: worst relative error %.3e over 1e5 steps\n", worst);
  EXPECT_LT(worst, 2e-4);
  EXPECT_GT(dem.rebuilds(), 10);  // the spheres did move through the box and collide
}

// A cloud of spheres with damping, friction and rolling resistance, no gravity, no walls: the pair
// forces are equal and opposite and the lever arms add up to the centre distance, so linear and
// angular momentum (orbital plus spin) are conserved to round-off.
TEST(Conservation, LinearAndAngularMomentumInFrictionalDampedCollisions) {
  DemSystem dem(testing::settings(2e-6), testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                                "poisson_ratio = 0.3\nrestitution = 0.5\nfriction = 0.5\n"
                                                                "rolling_friction = 0.1"));
  dem.set_threads(1);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 1e-3, m = testing::sphere_mass(r, 2500);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k)
        dem.add({{i * 2.05 * r, j * 2.05 * r, k * 2.05 * r}, {0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng)},
                 {300 * u(rng), 300 * u(rng), 300 * u(rng)}, r * (1 + 0.2 * u(rng)), m});
  const Vec3 p0 = dem.linear_momentum(), l0 = dem.angular_momentum();
  const double p_scale = 64 * m * 0.5, l_scale = p_scale * 8 * r;
  std::size_t most_contacts = 0;
  for (int k = 0; k < 5000; ++k) {
    dem.step();
    most_contacts = std::max(most_contacts, dem.contacts());
  }
  EXPECT_GT(most_contacts, 20u);
  const Vec3 dp = dem.linear_momentum() - p0, dl = dem.angular_momentum() - l0;
  std::printf("[oracle] momentum: relative change linear %.2e angular %.2e\n", norm(dp) / p_scale, norm(dl) / l_scale);
  EXPECT_LT(norm(dp) / p_scale, 1e-12);
  EXPECT_LT(norm(dl) / l_scale, 1e-11);
}

TEST(TimeStep, RefusesAStepAboveTheStatedFractionOfTheCriticalStep) {
  auto model = testing::contact_model(hertz(0.5));
  const double m = testing::sphere_mass(kR, kRho);
  DemSettings s = testing::settings(1e-5);
  // Rayleigh step (Li, Xu & Thornton 2005): pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
  const double rayleigh = M_PI * kR * std::sqrt(kRho / (1e7 / 2.6)) / (0.1631 * 0.3 + 0.8766);
  auto report = check_time_step(s, *model, kR, m);
  EXPECT_NEAR(report.scales.rayleigh_s, rayleigh, 1e-12);
  EXPECT_FALSE(report.too_large);
  s.time_step_s = 0.25 * rayleigh;  // above the default fraction 0.2
  EXPECT_TRUE(check_time_step(s, *model, kR, m).too_large);
}

}  // namespace
}  // namespace kiln::particles::dem
