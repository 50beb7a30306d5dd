// Lumped heating of a dry particle with a fixed heat-transfer coefficient:
//   T(t) = T_g - (T_g - T_0) exp(-t / tau),  tau = m c / (h A)
// for each integrator, with the convergence order of the fixed-step ones.
#include <gtest/gtest.h>

#include <cmath>

#include "support/drying_scene.hpp"
#include "thermal/thermal_batch.hpp"

namespace kiln::particles {
namespace {

constexpr double T0 = 300.0, Tg = 400.0, hA = 2e-3;  // K, K, W/K
constexpr double dry_mass = 1.7e-5, cp = 900.0;       // kg, J/(kg K)
const double tau = dry_mass * cp / hA;                 // 7.65 s

struct HeatingRun {
  ThermalModels models;
  ParticleConstants constants;
  WindowConstants window;
  explicit HeatingRun(const std::string& integrator) {
    testing::DryingSceneOptions o;
    o.drying = "";
    o.integrator = integrator;
    models = ThermalModels::from_scene(testing::drying_scene(o));
    constants.dry_mass_kg = {dry_mass};
    constants.diameter_m = {3e-3};
    // Only the heat arrays, as a heat-only core holds them: the moisture and mass-transfer ones
    // stay empty, so a read of them on this path would fail here.
    window.gas_temperature_K = {Tg};
    window.heat_conductance_W_per_K = {hA};
    window.external_heat_W = {0};
  }
  // Largest |T - T_exact| over windows of `window` s up to 30 s.
  double max_error(double window_s = 1.0) {
    auto integrator = models.integrator->make();
    ThermalBatch batch(models, constants, window, {}, 0, 1, models.integrator->relative_tolerance());
    std::vector<double> y{enthalpy_at(T0, dry_mass, 0, cp), 0.0};
    double worst = 0;
    for (double t = 0; t < 30 - 1e-9; t += window_s) {
      integrator->integrate(batch, t, t + window_s, y);
      const double T = temperature_from_enthalpy(y[0], dry_mass, 0, cp);
      worst = std::max(worst, std::abs(T - (Tg - (Tg - T0) * std::exp(-(t + window_s) / tau))));
      EXPECT_NEAR(y[1], y[0] - enthalpy_at(T0, dry_mass, 0, cp), 1e-12 * std::abs(y[0]))
          << "heat received equals enthalpy gained";
    }
    return worst;
  }
};

TEST(LumpedHeating, CvodeFollowsTheExponentialWithinItsTolerance) {
  EXPECT_LT(HeatingRun("model = \"cvode\"\nrtol = 1e-8").max_error(), 1e-5 * (Tg - T0));
  EXPECT_LT(HeatingRun("model = \"cvode\"\nrtol = 1e-4").max_error(), 1e-2 * (Tg - T0));
}

TEST(LumpedHeating, ImplicitEulerIsFirstOrder) {
  const double coarse = HeatingRun("model = \"implicit_euler\"\nstep_s = 0.2").max_error();
  const double fine = HeatingRun("model = \"implicit_euler\"\nstep_s = 0.1").max_error();
  EXPECT_LT(coarse, 0.02 * (Tg - T0));
  EXPECT_NEAR(coarse / fine, 2.0, 0.15);
}

TEST(LumpedHeating, ExplicitEulerIsFirstOrder) {
  const double coarse = HeatingRun("model = \"explicit_euler\"\nstep_s = 0.2").max_error();
  const double fine = HeatingRun("model = \"explicit_euler\"\nstep_s = 0.1").max_error();
  EXPECT_LT(coarse, 0.02 * (Tg - T0));
  EXPECT_NEAR(coarse / fine, 2.0, 0.15);
}

TEST(LumpedHeating, ExplicitEulerRefusesAnUnstableStep) {
  HeatingRun s("model = \"explicit_euler\"\nstep_s = 30");  // > 2 tau = 15.3 s
  try {
    (void)s.max_error(30.0);
    FAIL() << "expected the stability error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("step_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kiln::particles
