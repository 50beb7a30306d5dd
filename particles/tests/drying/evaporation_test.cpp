// Film and crust in series: the closed form against a direct solution for the crust-surface vapour
// pressure, continuity at crust appearance, zero rate at dry-out, and condensation.
#include <gtest/gtest.h>

#include <cmath>

#include "drying/constant_rate.hpp"
#include "drying/evaporation.hpp"
#include "drying/receding_core.hpp"
#include "kiln/properties/water.hpp"
#include "kiln/scene/scene_file.hpp"
#include "support/bisect.hpp"

namespace kiln::particles {
namespace {

const double p = 101325.0, T = 330.0, d0 = 3e-3, D = 2.8e-5;

DryingPoint point(double moisture, double critical, double gas_vapour_pressure) {
  DryingPoint pt;
  pt.temperature_K = T;
  pt.moisture_kg = moisture;
  pt.critical_moisture_kg = critical;
  pt.diameter_m = d0;
  pt.pressure_Pa = p;
  pt.log_gas_air_pressure = std::log(p - gas_vapour_pressure);
  pt.film_conductance_kg_per_s = evaporation::film_conductance(d0, 6.0, D, p, T);
  pt.vapour_diffusivity_m2_per_s = D;
  return pt;
}

RecedingCore core_model(double porosity, double tortuosity) {
  const auto scene = SceneFile::parse(fmt::format("[d]\ncrust_porosity = {}\ncrust_tortuosity = {}\n", porosity, tortuosity));
  return RecedingCore(scene.table("d"));
}

double rate(const DryingModel& m, const DryingPoint& pt) {
  double w = 0;
  m.evaporation_rates({&pt, 1}, {&w, 1});
  return w;
}

TEST(Evaporation, SeriesClosedFormEqualsFilmAndCrustSolvedForTheirInterface) {
  // BSL eq. 18.2-14 for each shell: W = G ln[(p - p_outer)/(p - p_inner)]. Find p_vo at the crust
  // surface where film flux = crust flux by bisection, without combining the resistances.
  const auto model = core_model(0.4, 2.5);
  const double critical = 1e-6, moisture = 0.3e-6;
  const auto pt = point(moisture, critical, 1000.0);
  const double d_core = d0 * std::cbrt(moisture / critical);
  const double g_crust = evaporation::crust_conductance(0.4 / 2.5 * D, p, T, d_core, d0);
  const double p_core = water::saturation_pressure(T);
  auto film = [&](double pvo) { return pt.film_conductance_kg_per_s * std::log((p - 1000.0) / (p - pvo)); };
  auto crust = [&](double pvo) { return g_crust * std::log((p - pvo) / (p - p_core)); };
  const double p_surface = testing::bisect([&](double pvo) { return film(pvo) - crust(pvo); }, 1000.0, p_core);
  EXPECT_NEAR(rate(model, pt) / film(p_surface), 1.0, 1e-12);
}

TEST(Evaporation, RateIsContinuousWhenTheCrustAppears) {
  const auto model = core_model(0.4, 2.5);
  const double critical = 1e-6;
  const double wet = rate(model, point(critical * (1 + 1e-9), critical, 0.0));
  const double crusted = rate(model, point(critical * (1 - 1e-9), critical, 0.0));
  EXPECT_NEAR(crusted / wet, 1.0, 1e-3);
  EXPECT_NEAR(wet, rate(ConstantRate(SceneFile::parse("[d]\n").table("d")), point(critical, critical, 0.0)), 1e-18);
}

TEST(Evaporation, RateFallsToZeroAtDryOut) {
  const auto model = core_model(0.4, 2.5);
  const double critical = 1e-6;
  const double full = rate(model, point(critical, critical, 0.0));
  EXPECT_LT(rate(model, point(critical * 1e-9, critical, 0.0)) / full, 1e-2);
  EXPECT_EQ(rate(model, point(0.0, critical, 0.0)), 0.0);
}

TEST(Evaporation, SupersaturatedGasCondensesInsteadOfBeingClamped) {
  const double over = 1.2 * water::saturation_pressure(T);
  const auto model = core_model(0.4, 2.5);
  EXPECT_LT(rate(model, point(0.0, 1e-6, over)), 0.0);       // a dry particle gets wet
  EXPECT_LT(rate(model, point(0.5e-6, 1e-6, over)), 0.0);    // condensation is film limited
  const ConstantRate constant(SceneFile::parse("[d]\n").table("d"));
  EXPECT_LT(rate(constant, point(0.0, 0.0, over)), 0.0);
  // Saturated gas at the particle temperature: no net transfer.
  EXPECT_NEAR(rate(constant, point(1e-6, 0.0, water::saturation_pressure(T))), 0.0, 1e-20);
}

}  // namespace
}  // namespace kiln::particles
