// Issue 13, item 10 (fluid side): a gas at 300 m/s (Mach 0.86 at 300 K) or at 2000 K ran without a
// word. The solver takes the gas as incompressible (valid below Mach 0.3) and its properties are
// fitted over 250-650 K: leaving either range is said once per run, naming the cell and the value.
// Oracle for the Mach number: the speed of sound of air as an ideal gas, sqrt(1.4 x 287.05 J/(kg K) x T).
#include <gtest/gtest.h>

#include <cmath>

#include "kiln/log/log_capture.hpp"
#include "support/cases.hpp"

namespace kiln::fluid {
namespace {

// A channel 1 m long along x with an inlet at `speed` m/s and gas at `temperature` K; `density` is
// the humid_air density form (empty: its default).
std::string channel(double speed, double temperature, const std::string& density = "") {
  return fmt::format(R"(
[fluid.initial]
temperature_K = {T}
velocity_m_s = [{u}, 0.0, 0.0]
{grid}{gas}[fluid.time]
courant = 0.5
{bc})",
                     fmt::arg("u", speed), fmt::arg("T", temperature),
                     fmt::arg("grid", testing::grid({1.0, 0.1, 0.1}, {10, 1, 1})), fmt::arg("gas", testing::humid_air_gas(temperature) + (density.empty() ? "" : fmt::format("density = \"{}\"\n", density))),
                     fmt::arg("bc", testing::through_x(fmt::format(R"(type = "inlet", normal_velocity_m_s = {}, temperature_K = {})",
                                                                    speed, temperature))));
}

// Runs five windows of the channel; returns what was logged.
std::string warnings_of(double speed, double temperature, const std::string& density = "") {
  FluidSolver s(SceneFile::parse(channel(speed, temperature, density)));
  log::LogCapture log;
  const double window = 5.0 / speed;
  for (int w = 0; w < 5; ++w) s.advance(w * window, window);
  return log.text();
}

std::size_t count(const std::string& text, const std::string& words) {
  std::size_t n = 0;
  for (auto at = text.find(words); at != std::string::npos; at = text.find(words, at + 1)) ++n;
  return n;
}

TEST(ModelRange, GasAboveMachPointThreeIsSaidOnceNamingTheCellAndTheMachNumber) {
  const double mach = 300.0 / std::sqrt(1.4 * 287.05 * 300.0);  // 0.864
  const std::string log = warnings_of(300.0, 300.0);
  EXPECT_EQ(count(log, "fluid: the gas reaches Mach"), 1u) << log;
  EXPECT_NE(log.find(fmt::format("Mach {:.2f} (300 m/s at 300 K) at cell (", mach)), std::string::npos) << log;
  EXPECT_NE(log.find("holds below Mach 0.3"), std::string::npos) << log;
  EXPECT_EQ(count(warnings_of(50.0, 300.0), "Mach"), 0u) << "Mach 0.14 is in range";
}

TEST(ModelRange, GasOutsideTheFittedTemperaturesIsSaidOnce) {
  const std::string hot = warnings_of(5.0, 2000.0);
  EXPECT_EQ(count(hot, "outside 250-650 K, where the gas properties were fitted"), 1u) << hot;
  EXPECT_NE(hot.find("the gas reaches 2000 K at cell ("), std::string::npos) << hot;
  EXPECT_EQ(count(warnings_of(5.0, 400.0), "fitted"), 0u);
  EXPECT_EQ(count(warnings_of(5.0, 200.0), "fitted"), 1u);
}

// The low-Mach ideal gas is checked alike, and says what it neglects.
TEST(ModelRange, LowMachGasAboveMachPointThreeAndOutsideTheFitsIsSaidOnce) {
  const std::string fast = warnings_of(300.0, 300.0, "ideal_gas");
  EXPECT_EQ(count(fast, "fluid: the gas reaches Mach"), 1u) << fast;
  EXPECT_NE(fast.find("(low-Mach: the flow's pressure changes do not compress it), which holds below Mach 0.3"),
            std::string::npos) << fast;
  EXPECT_EQ(count(warnings_of(50.0, 300.0, "ideal_gas"), "Mach"), 0u);
  EXPECT_EQ(count(warnings_of(5.0, 2000.0, "ideal_gas"), "outside 250-650 K, where the gas properties were fitted"), 1u);
}

}  // namespace
}  // namespace kiln::fluid
