// The books close: for every integrator and drying model, the change of particle enthalpy equals
// heat received minus vapour enthalpy carried away, and the water lost equals the vapour released,
// to 1e-9 relative (the enthalpy formulation makes these linear invariants of the ODE, which BDF
// and the Euler methods keep exactly; round-off is what remains).
#include <gtest/gtest.h>

#include "runs/thermal_ledger.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles {
namespace {

struct Case {
  const char* name;
  const char* drying;
  const char* integrator;
  double gas_temperature_K;
  double relative_humidity;
};

class Balance : public ::testing::TestWithParam<Case> {};

TEST_P(Balance, EnergyAndWaterCloseToOneInABillion) {
  const Case c = GetParam();
  testing::DryingSceneOptions o;
  o.drying = c.drying;
  o.integrator = c.integrator;
  ThermalCore core(testing::drying_scene(o));
  for (double d : {1e-3, 2e-3, 3e-3, 5e-3}) core.append({d, 293.15, 0.35});
  ThermalLedger ledger(core);
  testing::run_windows(core, testing::dry_air(c.gas_temperature_K, 1.5, c.relative_humidity), 900.0, 2.0,
                       [&](double) { ledger.add_window(core); });
  const auto closure = ledger.close(core);
  EXPECT_LT(closure.energy_relative_residual(), 1e-9) << closure.verdict(1e-9);
  EXPECT_LT(closure.water_relative_residual(), 1e-9) << closure.verdict(1e-9);
  EXPECT_GT(std::abs(closure.energy_change_J), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Models, Balance,
    // Saturated warm gas around cold particles condenses on them before they warm up and dry.
    ::testing::Values(Case{"heating_cvode", "", "model = \"cvode\"", 373.15, 0.0},
                      Case{"constant_rate_cvode", "constant_rate", "model = \"cvode\"", 373.15, 0.0},
                      Case{"receding_core_cvode", "receding_core", "model = \"cvode\"\nrtol = 1e-4", 373.15, 0.0},
                      Case{"receding_core_implicit", "receding_core", "model = \"implicit_euler\"\nstep_s = 0.5", 373.15, 0.0},
                      Case{"receding_core_explicit", "receding_core", "model = \"explicit_euler\"\nstep_s = 0.05", 373.15, 0.0},
                      Case{"condensing_cvode", "receding_core", "model = \"cvode\"", 330.0, 1.0},
                      Case{"condensing_implicit", "constant_rate", "model = \"implicit_euler\"\nstep_s = 1", 330.0, 1.0}),
    [](const auto& case_info) { return std::string(case_info.param.name); });

}  // namespace
}  // namespace kiln::particles
