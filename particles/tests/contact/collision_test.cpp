// Normal collisions of two spheres and of a sphere with a wall, against the analytical restitution
// coefficient and contact duration of each model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "contact/hertz_mindlin.hpp"
#include "contact/linear_spring_dashpot.hpp"
#include "dem/dem_test_support.hpp"

namespace kiln::particles::dem {
namespace {

struct Impact {
  double restitution = 0;  // rebound / approach speed (normal)
  double duration = 0;     // time with overlap [s]
};

// Two equal spheres approaching head on along x at +-v (or one sphere falling on a floor at z = 0
// when `wall`); no gravity. Steps until the contact has ended.
Impact collide(std::unique_ptr<contact::ContactModel> model, double r, double m, double v, double dt, bool wall) {
  DemSystem dem(testing::settings(dt), std::move(model), wall ? testing::floor_at(0.0) : decltype(testing::floor_at(0)){});
  dem.set_threads(1);
  if (wall) {
    dem.add({{0, 0, r + 2 * v * dt}, {0, 0, -v}, {}, r, m});
  } else {
    dem.add({{-r - v * dt, 0, 0}, {v, 0, 0}, {}, r, m});
    dem.add({{r + v * dt, 0, 0}, {-v, 0, 0}, {}, r, m});
  }
  auto gap = [&] {
    return wall ? dem.position(0).z - r : dem.position(1).x - dem.position(0).x - 2 * r;
  };
  Impact out;
  bool started = false;
  double t_start = 0;
  for (int k = 0; k < 2000000; ++k) {
    dem.step();
    if (!started && gap() < 0) {
      started = true;
      // interpolate the moment of first touch within the step (the spheres move at ~v there)
      t_start = dem.time() + gap() / (wall ? v : 2 * v);
    }
    if (started && gap() >= 0) {
      const double vr = wall ? dem.velocity(0).z : dem.velocity(1).x - dem.velocity(0).x;
      const double t_end = dem.time() - gap() / (wall ? vr : vr);
      out.restitution = wall ? vr / v : vr / (2 * v);
      out.duration = t_end - t_start;
      return out;
    }
  }
  ADD_FAILURE() << "contact did not end";
  return out;
}

constexpr double kR = 2e-3, kRho = 2500, kV = 0.5;

// Compares with the oracle and prints the relative errors (for the closing note).
void check(const Impact& hit, double e, double tc, double tol_e, double tol_t, const char* what) {
  std::printf("[oracle] %s: e = %.6f (oracle %.6f, rel. error %.1e), t_c = %.5e s (oracle %.5e, rel. error %.1e)\n",
              what, hit.restitution, e, std::abs(hit.restitution / e - 1), hit.duration, tc,
              tc > 0 ? std::abs(hit.duration / tc - 1) : 0.0);
  EXPECT_NEAR(hit.restitution, e, tol_e * e) << what;
  if (tc > 0) {
    EXPECT_NEAR(hit.duration, tc, tol_t * tc) << what;
  }
}

TEST(NormalCollision, LinearSpringDashpotPairMatchesAnalyticRestitutionAndDuration) {
  const double m = testing::sphere_mass(kR, kRho), kn = 2e4, e = 0.7;
  // Oracle: damped linear oscillator of m* = m/2 (Tsuji et al. 1992): e exact, t_c = pi/omega_d.
  const double tc = contact::linear_contact_time(kn, 0.5 * m, e);
  const auto hit = collide(testing::contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 2e4\n"
                                                  "restitution = 0.7\nfriction = 0.0"),
                           kR, m, kV, tc / 400, false);
  check(hit, e, tc, 2e-3, 5e-3, "linear pair");
}

TEST(NormalCollision, LinearSpringDashpotWallMatchesAnalyticRestitutionAndDuration) {
  const double m = testing::sphere_mass(kR, kRho), e = 0.5;
  const double tc = contact::linear_contact_time(2e4, m, e);  // wall: m* = m
  const auto hit = collide(testing::contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 2e4\n"
                                                  "restitution = 0.5\nfriction = 0.0"),
                           kR, m, kV, tc / 400, true);
  check(hit, e, tc, 2e-3, 5e-3, "linear wall");
}

// Hertz (Johnson 1985, sec. 11.4): elastic impact lasts t = 2.94328 delta_max / v with
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), v the approach speed.
double hertz_duration(double m_eff, double r_eff, double e_star, double v) {
  const double dmax = std::pow(15.0 * m_eff * v * v / (16.0 * e_star * std::sqrt(r_eff)), 0.4);
  return 2.94328 * dmax / v;
}

TEST(NormalCollision, HertzElasticPairLastsTheHertzTimeAndReboundsFully) {
  const double m = testing::sphere_mass(kR, kRho), E = 1e8, nu = 0.3;
  const double e_star = contact::effective_modulus(E, nu, E, nu);
  const double tc = hertz_duration(0.5 * m, 0.5 * kR, e_star, 2 * kV);
  const auto hit = collide(testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                  "poisson_ratio = 0.3\nrestitution = 1.0\nfriction = 0.0"),
                           kR, m, kV, tc / 400, false);
  check(hit, 1.0, tc, 1e-4, 5e-3, "hertz elastic pair");
}

TEST(NormalCollision, HertzElasticWallLastsTheHertzTime) {
  const double m = testing::sphere_mass(kR, kRho), E = 1e8, nu = 0.3;
  const double e_star = contact::effective_modulus(E, nu, E, nu);  // the wall has the particle's moduli
  const double tc = hertz_duration(m, kR, e_star, kV);
  const auto hit = collide(testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                  "poisson_ratio = 0.3\nrestitution = 1.0\nfriction = 0.0"),
                           kR, m, kV, tc / 400, true);
  check(hit, 1.0, tc, 1e-4, 5e-3, "hertz elastic wall");
}

// With the damping of eq. 8 and beta of eq. 11 the Hertz contact returns the input restitution at
// any impact speed (Tsuji et al. 1992, Powder Technol. 71:239; the sqrt(5/6) factor makes it exact).
TEST(NormalCollision, HertzDampedRestitutionEqualsInputAtTwoSpeeds) {
  const double m = testing::sphere_mass(kR, kRho);
  for (const double v : {0.1, 1.0}) {
    for (const bool wall : {false, true}) {
      const double tc = hertz_duration(0.5 * m, 0.5 * kR, contact::effective_modulus(1e8, 0.3, 1e8, 0.3), v);
      const auto hit = collide(testing::contact_model("model = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e8\n"
                                                      "poisson_ratio = 0.3\nrestitution = 0.8\nfriction = 0.0"),
                               kR, m, v, tc / 400, wall);
      check(hit, 0.8, 0.0, 2.5e-3, 0.0, wall ? "hertz damped wall" : "hertz damped pair");
    }
  }
}

// Walton (Rocky seed eq. 4-12): loading K_nl, unloading K_nu = K_nl/eps^2, so e = eps. The force
// acts for (pi/2)(sqrt(m*/K_nl) + sqrt(m*/K_nu)); the spheres then still overlap by the plastic
// residue s_res = s_max (1 - eps^2), s_max = v sqrt(m*/K_nl), which they leave at eps v.
TEST(NormalCollision, WaltonHysteresisReturnsEpsilonAndTwoQuarterPeriods) {
  const double m = testing::sphere_mass(kR, kRho), ep = 1e6, eps = 0.6;
  const double k_load = ep * kR;  // pair of equal diameters d: K_nl = E_p d / 2
  const double a = std::sqrt(0.5 * m / k_load);
  const double tc = 0.5 * M_PI * (a + eps * a) + a * (1 - eps * eps) / eps;
  const auto hit = collide(testing::contact_model("model = \"walton_hysteresis\"\nloading_stiffness_modulus_Pa = 1e6\n"
                                                  "restitution = 0.6\nfriction = 0.0"),
                           kR, m, kV, tc / 400, false);
  check(hit, eps, tc, 5e-3, 5e-3, "walton pair");
}

}  // namespace
}  // namespace kiln::particles::dem
