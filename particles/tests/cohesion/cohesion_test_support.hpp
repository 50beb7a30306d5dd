#pragma once
// Pairs of spheres and spheres on a floor with a liquid bridge, for the cohesion tests; and the
// published equations the tests compare with, written out here from the papers (not from the code).
#include <cmath>
#include <memory>
#include <string>

#include "cohesion/registry.hpp"
#include "dem/dem_test_support.hpp"

namespace kiln::particles::dem::testing {

inline std::unique_ptr<cohesion::CohesionModel> cohesion_model(const std::string& body) {
  const auto scene = SceneFile::parse("[cohesion]\n" + body + "\n", "test.toml");
  return select<cohesion::CohesionModel>(cohesion::cohesion_models(), "cohesion", scene.table("cohesion"));
}

/// A soft linear contact: only the instant of bridge formation touches.
inline std::unique_ptr<contact::ContactModel> soft_contact() {
  return contact_model("model = \"linear_spring_dashpot\"\nnormal_stiffness_N_per_m = 1e3\nrestitution = 0.5\nfriction = 0.3");
}

/// Mikami, Kamiya & Horio 1998 (powder-dryer seed eq. 10-16): F = pi gamma R [exp(A H/R + B) + C]
/// with v = V / R^3; particle-particle (eq. 11-13, C's constant 0.078 as in Mikami et al.) or
/// particle-wall (eq. 14-16).
inline double mikami_paper(double R, double H, double V, double gamma, double theta, bool wall) {
  const double v = V / (R * R * R), l = std::log(v), t2 = theta * theta;
  const double A = wall ? -1.9 * std::pow(v, -0.51) : -1.1 * std::pow(v, -0.53);
  const double B = wall ? (-0.016 * l - 0.76) * t2 - 0.12 * l + 1.2 : (-0.34 * l - 0.96) * t2 - 0.019 * l + 0.48;
  const double C = wall ? 0.013 * l + 0.18 : 0.0042 * l + 0.078;
  return M_PI * gamma * R * (std::exp(A * H / R + B) + C);
}

/// Rupture distance, seed eq. 19 (Lian, Thornton & Adams 1993): (1 + theta/2) V^(1/3).
inline double rupture_paper(double V, double theta) { return (1 + 0.5 * theta) * std::cbrt(V); }

/// Bridge volume from the seed's moisture content: V_lb = (percent / 100) (4/3) pi R^3.
inline double volume_of_percent(double percent, double R) { return percent / 100.0 * 4.0 / 3.0 * M_PI * R * R * R; }

/// Two spheres on the x axis (particle 0 at the origin) with a bridge formed at contact; heavy, so
/// that the bridge hardly moves them.
struct BridgedPair {
  DemSystem dem;
  double r0, r1;

  BridgedPair(const std::string& cohesion, double radius0, double radius1, double dt = 1e-9, double mass = 1.0)
      : dem(settings(dt), soft_contact()), r0(radius0), r1(radius1) {
    dem.set_threads(1);
    dem.set_cohesion(cohesion_model(cohesion));
    dem.add({{0, 0, 0}, {}, {}, r0, mass});
    dem.add({{r0 + r1 - 1e-12, 0, 0}, {}, {}, r1, mass});
    dem.step();  // the surfaces touch: the bridge forms
  }
  /// Moves particle 1 to surface separation `sep`, both at rest (or with the given velocities), steps.
  void place(double sep, const Vec3& v0 = {}, const Vec3& v1 = {}) {
    dem.set_position(0, {0, 0, 0});
    dem.set_position(1, {r0 + r1 + sep, 0, 0});
    dem.set_velocity(0, v0);
    dem.set_velocity(1, v1);
    dem.set_omega(0, {});
    dem.set_omega(1, {});
    dem.step();
  }
  [[nodiscard]] double separation() const { return dem.position(1).x - dem.position(0).x - r0 - r1; }
  /// Attraction on particle 0 (along +x) [N].
  [[nodiscard]] double attraction() const { return dem.force(0).x; }
};

}  // namespace kiln::particles::dem::testing
