// Inlets with a velocity schedule (schedule_time_s, schedule_normal_velocity_m_s): the gas that
// enters in each step is rho A U(t_end) dt with U linear between the schedule points and held
// outside them (the ramp of a fluidised bed).
#include <gtest/gtest.h>

#include <vector>

#include "support/cases.hpp"
#include "kiln/testing/error_of.hpp"

namespace kiln::fluid {
namespace {

constexpr double rho = 1.2, A = 0.04 * 0.02;

// a vertical column, the inlet at the bottom (z_min) with a hold, a ramp and a plateau
std::string column(const std::string& bottom, const std::string& top = R"(type = "outlet", pressure_Pa = 101325.0)") {
  return fmt::format(R"({flow}[fluid.grid]
size_m = [0.04, 0.02, 0.16]
cells = [2, 1, 8]
{gas}[fluid.time]
courant = 0.5
max_time_step_s = 2e-3
{bc})",
                     fmt::arg("flow", testing::flow_only), fmt::arg("gas", testing::constant_gas(1.2, 1.9e-5)),
                     fmt::arg("bc", testing::through_z(bottom, top)));
}

// the oracle, written out independently of the solver: 0 until 0.05 s, linear to 1.5 m/s at 0.25 s, held
double ramp(double t) {
  if (t <= 0.05) return 0.0;
  if (t >= 0.25) return 1.5;
  return 1.5 * (t - 0.05) / 0.20;
}

TEST(InletSchedule, InflowEachStepFollowsTheLinearScheduleAtTheStepEnd) {
  FluidSolver s(SceneFile::parse(column(
      R"(type = "inlet", schedule_time_s = [0.0, 0.05, 0.25], schedule_normal_velocity_m_s = [0.0, 0.0, 1.5])")));
  std::vector<double> worst{0.0};
  int steps = 0, ramp_steps = 0;
  s.on_step([&](const StepRecord& r) {
    const double expected = rho * A * ramp(r.time_s) * r.dt_s;
    worst[0] = std::max(worst[0], std::abs(r.mass.in - expected));
    ++steps;
    if (r.time_s > 0.05 && r.time_s < 0.25) ++ramp_steps;
  });
  s.advance(0.0, 0.4);
  EXPECT_GT(ramp_steps, 10);  // the ramp was resolved, not jumped over
  EXPECT_LT(worst[0], 1e-12 * rho * A * 1.5 * 2e-3) << "largest deviation of the inflow per step [kg]";
  // incompressible gas: what enters leaves (to the pressure tolerance)
  const auto& tot = s.totals();
  EXPECT_NEAR(tot.mass.out / tot.mass.in, 1.0, 1e-6);
  // and the gas in the column moves at the plateau velocity at the end
  const auto f = s.gas_fields();
  for (std::size_t c = 0; c < f.gas_temperature().size(); ++c) EXPECT_NEAR(f.gas_velocity()[3 * c + 2], 1.5, 1e-6);
}

TEST(InletSchedule, AScheduleOnTheUpperSidePointsDownIntoTheDomain) {
  FluidSolver s(SceneFile::parse(column(R"(type = "outlet", pressure_Pa = 101325.0)",
                                        R"(type = "inlet", schedule_time_s = [0.1], schedule_normal_velocity_m_s = [0.7])")));
  s.advance(0.0, 0.1);
  const auto f = s.gas_fields();
  for (std::size_t c = 0; c < f.gas_temperature().size(); ++c) EXPECT_NEAR(f.gas_velocity()[3 * c + 2], -0.7, 1e-6);
}

std::string error_of(const std::string& inlet) {
  return kiln::testing::error_of([&] { FluidSolver s(SceneFile::parse(column(inlet), "bad.toml")); });
}

TEST(InletSchedule, BadSchedulesAreRefusedNamingTheKey) {
  const auto m1 = error_of(R"(type = "inlet", schedule_time_s = [0.0, 0.2, 0.2], schedule_normal_velocity_m_s = [0, 1, 2])");
  EXPECT_NE(m1.find("schedule_time_s"), std::string::npos) << m1;
  EXPECT_NE(m1.find("increase"), std::string::npos) << m1;
  const auto m2 = error_of(R"(type = "inlet", schedule_time_s = [0.0, 0.2], schedule_normal_velocity_m_s = [0.0])");
  EXPECT_NE(m2.find("schedule_normal_velocity_m_s"), std::string::npos) << m2;
  const auto m3 = error_of(R"(type = "inlet", schedule_time_s = [0.0, 0.2], schedule_normal_velocity_m_s = [0.0, -1.0])");
  EXPECT_NE(m3.find("schedule_normal_velocity_m_s"), std::string::npos) << m3;
  const auto m4 = error_of(
      R"(type = "inlet", normal_velocity_m_s = 1.0, schedule_time_s = [0.0], schedule_normal_velocity_m_s = [1.0])");
  EXPECT_NE(m4.find("schedule_time_s"), std::string::npos) << m4;
}

}  // namespace
}  // namespace kiln::fluid
