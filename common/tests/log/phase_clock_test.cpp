// PhaseClock: the phases add up to the wall time measured independently around the same work, each
// lap goes to the phase named, and the summary line carries the parseable keys the benchmark reads.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "kiln/log/phase_clock.hpp"

namespace kiln::log {
namespace {

TEST(PhaseClock, LapsBookTheTimeSinceThePreviousLapToTheNamedPhase) {
  const auto t0 = std::chrono::steady_clock::now();
  PhaseClock c({"a", "b"});
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  c.lap(1);
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  c.lap(0);
  c.lap(0);  // an empty lap adds (almost) nothing
  const double outside = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(c.seconds(1), 0.030);
  EXPECT_GE(c.seconds(0), 0.010);
  EXPECT_LE(c.total_s(), outside);          // the clock ran inside the measured interval
  EXPECT_DOUBLE_EQ(c.total_s(), c.seconds(0) + c.seconds(1));
  const std::string s = c.summary(2.0);
  EXPECT_EQ(s.rfind("timing: wall_s=", 0), 0u) << s;
  // sleeping costs no CPU time: cpu_s stays well below the 40 ms slept
  EXPECT_LT(c.cpu_s(), 0.030);
  for (const char* key : {" simulated_s=2 ", " wall_per_simulated_s=", " cpu_s=", " a_s=", " a_pct=", " b_s=", " b_pct="})
    EXPECT_NE(s.find(key), std::string::npos) << key << " in " << s;
  c.restart();
  EXPECT_EQ(c.total_s(), 0.0);
}

}  // namespace
}  // namespace kiln::log
