// Numerical and physical extremes: no NaN, moisture never negative (dry-out reaches exactly zero),
// temperature inside [T0, T_gas] for particles that start below the wet bulb, books closed.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <iomanip>
#include <stdexcept>
#include <string>
#include <vector>

#include "runs/thermal_ledger.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles {
namespace {

struct Extreme {
  const char* name;
  double diameter_m;
  double gas_temperature_K;
  double slip_m_per_s;
  double relative_humidity;
  double window_s;
  double duration_s;
  const char* heat_transfer;
  const char* integrator;
  bool expect_dry;
};

class Extremes : public ::testing::TestWithParam<Extreme> {};

TEST_P(Extremes, StaysFiniteBoundedAndConservative) {
  const Extreme e = GetParam();
  testing::DryingSceneOptions o;
  o.heat_transfer = e.heat_transfer;
  o.integrator = e.integrator;
  ThermalCore core(testing::drying_scene(o));
  const double T0 = 280.0;
  core.append({e.diameter_m, T0, 0.35});
  const double m0 = core.moisture_kg()[0];
  ThermalLedger ledger(core);
  const bool condensing = e.relative_humidity >= 1.0;
  // Bounds hold to within ten times the integrators' relative tolerance (1e-6) of the span.
  const double slack = 1e-5 * std::abs(e.gas_temperature_K - T0);
  testing::run_windows(core, testing::dry_air(e.gas_temperature_K, e.slip_m_per_s, e.relative_humidity), e.duration_s,
                       e.window_s, [&](double t) {
                         ledger.add_window(core);
                         const double T = core.temperature_K()[0], m = core.moisture_kg()[0];
                         ASSERT_TRUE(std::isfinite(T) && std::isfinite(m)) << "t = " << t;
                         ASSERT_GE(m, 0.0) << "t = " << t;
                         if (!condensing) {
                           ASSERT_LE(m, m0 * (1 + 1e-12));
                           ASSERT_GE(T, T0 - slack) << "t = " << t;
                         }
                         ASSERT_LE(T, std::max(T0, e.gas_temperature_K) + slack) << std::setprecision(15) << "t = " << t << " T = " << T;
                       });
  if (e.expect_dry) {
    EXPECT_EQ(core.moisture_kg()[0], 0.0) << "dry-out reaches exactly zero";
    EXPECT_EQ(core.regime(0), Regime::dry);
    EXPECT_NEAR(core.temperature_K()[0], e.gas_temperature_K, 1e-3) << "after dry-out it heats to the gas";
  }
  const auto closure = ledger.close(core);
  EXPECT_LT(closure.energy_relative_residual(), 1e-9) << closure.verdict(1e-9);
  EXPECT_LT(closure.water_relative_residual(), 1e-9) << closure.verdict(1e-9);
}

const char* cvode = "model = \"cvode\"";
const char* implicit = "model = \"implicit_euler\"\nstep_s = 0.5";

INSTANTIATE_TEST_SUITE_P(
    Drying, Extremes,
    ::testing::Values(
        Extreme{"ten_micrometres_in_800K", 10e-6, 800.0, 0.1, 0.0, 1e-3, 0.5, "ranz_marshall", cvode, true},
        Extreme{"ten_micrometres_implicit", 10e-6, 800.0, 0.1, 0.0, 1e-2, 0.5, "ranz_marshall", implicit, true},
        Extreme{"hundred_millimetres", 0.1, 413.15, 2.0, 0.0, 60.0, 7200.0, "ranz_marshall", cvode, false},
        Extreme{"dry_out_then_heat", 2e-3, 413.15, 2.0, 0.0, 5.0, 1500.0, "ranz_marshall", cvode, true},
        Extreme{"saturated_gas", 3e-3, 350.0, 1.0, 1.0, 5.0, 600.0, "ranz_marshall", cvode, false},
        Extreme{"reynolds_zero", 3e-3, 373.15, 0.0, 0.0, 5.0, 600.0, "ranz_marshall", cvode, false},
        Extreme{"reynolds_1e5", 30e-3, 300.0, 52.0, 0.0, 5.0, 600.0, "li_mason", cvode, false},
        Extreme{"microsecond_windows", 3e-3, 373.15, 1.0, 0.0, 1e-6, 1e-3, "ranz_marshall", cvode, false},
        Extreme{"ten_second_windows", 3e-3, 373.15, 1.0, 0.0, 10.0, 2000.0, "gunn", cvode, true},
        Extreme{"ten_second_windows_implicit", 3e-3, 373.15, 1.0, 0.0, 10.0, 2000.0, "gunn",
                "model = \"implicit_euler\"\nstep_s = 10", true}),
    [](const auto& case_info) { return std::string(case_info.param.name); });

// Issue 13, item 10: implicit Euler with steps of 70 and 100 s kept a 3 mm bead at 1.5e-8 kg of
// water, 2-3 K above the gas, for 10,000 s (Newton took tiny updates near dry-out for converged).
// The oracle is the equilibrium: a bead in dry-ish hot gas dries out completely and takes the gas
// temperature, never exceeding it on the way (it starts colder and only evaporation cools it;
// backward Euler keeps that: T_new = (C T_0 + h hA T_g - dm L) / (C + h hA) with dm >= 0), to within
// Newton's tolerance (1e-6 of the enthalpy relative to 298.15 K: 1e-4 K here).
TEST(ImplicitEuler, LongStepsDryTheBeadOutAndEndAtTheGasTemperature) {
  for (const double step : {70.0, 100.0}) {
    testing::DryingSceneOptions o;
    o.critical_moisture = 0.2;
    o.crust_porosity = 0.3;
    o.crust_tortuosity = 4.0;
    o.integrator = fmt::format("model = \"implicit_euler\"\nstep_s = {}", step);
    ThermalCore core(testing::drying_scene(o));
    core.append({3e-3, 293.15, 0.4});
    ThermalLedger ledger(core);
    const GasSample gas = testing::dry_air(373.15, 0.5, 0.01);
    testing::run_windows(core, gas, 143 * step, step, [&](double t) {
      ledger.add_window(core);
      EXPECT_LE(core.temperature_K()[0], gas.temperature_K + 1e-4) << "step " << step << " s, t = " << t;
    });
    EXPECT_EQ(core.moisture_kg()[0], 0.0) << "step " << step << " s";
    EXPECT_EQ(core.regime(0), Regime::dry) << "step " << step << " s";
    EXPECT_NEAR(core.temperature_K()[0], gas.temperature_K, 1e-4) << "step " << step << " s";
    EXPECT_EQ(ledger.close(core).verdict(1e-9), "") << "step " << step << " s";
  }
}

// A step Newton cannot solve at any sub-step (here a gas temperature that is not a number) is
// refused with one line saying where and what to do.
TEST(ImplicitEuler, AStepNewtonCannotSolveIsRefusedWithOneLine) {
  testing::DryingSceneOptions o;
  o.integrator = "model = \"implicit_euler\"\nstep_s = 1";
  ThermalCore core(testing::drying_scene(o));
  core.append({3e-3, 300.0, 0.3});
  std::vector<GasSample> gas(1, testing::dry_air(373.15, 1.0));
  gas[0].temperature_K = std::nan("");
  try {
    core.advance(5.0, 1.0, gas, {});
    FAIL() << "a step without a solution passed";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("implicit_euler: Newton does not converge in the window from t = 5 s even at a sub-step of"),
              std::string::npos) << m;
    EXPECT_NE(m.find("use cvode or a smaller step_s"), std::string::npos) << m;
  }
}

// Whatever goes wrong inside a window (here a gas temperature that is not a number, which the
// coupling refuses before it gets this far), no state that is not finite leaves the core: advance()
// throws and names the particle.
TEST(ThermalCoreGuard, AStateThatIsNotFiniteStopsTheRunNamingTheParticle) {
  testing::DryingSceneOptions o;
  o.integrator = "model = \"explicit_euler\"\nstep_s = 0.01";
  ThermalCore core(testing::drying_scene(o));
  core.append({3e-3, 300.0, 0.3});
  core.append({2e-3, 300.0, 0.3});
  std::vector<GasSample> gas(2, testing::dry_air(373.15, 1.0));
  core.advance(0.0, 1.0, gas, {});
  gas[1].temperature_K = std::nan("");
  try {
    core.advance(1.0, 1.0, gas, {});
    FAIL() << "a NaN state passed";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 1 (diameter 0.002 m) has enthalpy"), std::string::npos) << m;
    EXPECT_NE(m.find("nan"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace kiln::particles
