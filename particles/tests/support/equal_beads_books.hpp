#pragma once
// The books of `count` equal wet beads (issue 13, item 4: the prescribed-gas reproduction, with
// explicit Euler sub-steps as long as the window so that a million beads take seconds) through
// `windows` windows of `window_s`, and the check that only round-off is left in them.
#include <cstdio>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "runs/thermal_ledger.hpp"
#include "support/drying_scene.hpp"
#include "support/run_core.hpp"

namespace kiln::particles::testing {

inline LedgerClosure books_of_equal_beads(std::size_t count, int windows, double window_s) {
  DryingSceneOptions o;
  o.integrator = fmt::format("model = \"explicit_euler\"\nstep_s = {}\nbatch_size = 1024", window_s);
  o.critical_moisture = 0.2;
  ThermalCore core(drying_scene(o));
  for (std::size_t i = 0; i < count; ++i) core.append({3e-3, 293.15, 0.4});
  ThermalLedger ledger(core);
  run_windows(core, dry_air(373.15, 0.5, 0.01), windows * window_s, window_s, [&](double) { ledger.add_window(core); });
  return ledger.close(core);
}

inline void expect_round_off_only(const LedgerClosure& c, const char* what) {
  EXPECT_GT(c.water_evaporated_kg, 0.0) << what;
  EXPECT_LT(c.energy_relative_residual(), 1e-13) << what << ": " << c.verdict(0.0);
  EXPECT_LT(c.water_relative_residual(), 1e-13) << what << ": " << c.verdict(0.0);
  EXPECT_EQ(c.verdict(1e-9), "") << what;
  std::printf("%s: energy closes to %.2e, water to %.2e\n", what, c.energy_relative_residual(),
              c.water_relative_residual());
}

}  // namespace kiln::particles::testing
