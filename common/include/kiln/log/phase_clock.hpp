#pragma once
// Wall time by phase of a run loop, cheap enough to call every DEM sub-step (one steady_clock read
// per lap, about 20 ns). lap(p) books the time since the previous lap (or since the clock was made)
// to phase p, so the phases add up to the elapsed time exactly and nothing is counted twice.
//
//   PhaseClock clock({"dem", "drying", "bridge"});
//   ... work ...; clock.lap(0);   // the work since the last lap was DEM
//   spdlog::info("{}", clock.summary(simulated_s));
//
// The summary line has a fixed, parseable form (bench/coupled/coupled_bench.py reads it):
//   timing: wall_s=12.3 simulated_s=10 wall_per_simulated_s=1.23 cpu_s=11.9 dem_s=4.5 dem_pct=36.6 ...
// cpu_s is the process's CPU time (all threads) over the same span: on a loaded machine wall_s grows
// with the load, cpu_s much less.
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <ctime>
#include <fmt/format.h>
#include <string>
#include <utility>
#include <vector>

namespace kiln::log {

class PhaseClock {
 public:
  explicit PhaseClock(std::vector<std::string> phases)
      : names_(std::move(phases)), seconds_(names_.size(), 0.0), start_(clock::now()), last_(start_),
        cpu_start_(std::clock()) {}

  /// Books the wall time since the previous lap to `phase`.
  void lap(std::size_t phase) {
    const auto now = clock::now();
    seconds_[phase] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
  /// Forgets what was booked so far (for example after a set-up that should not count).
  void restart() {
    std::fill(seconds_.begin(), seconds_.end(), 0.0);
    start_ = last_ = clock::now();
    cpu_start_ = std::clock();
  }
  /// CPU time of the process (all threads) since the clock was made or restarted.
  [[nodiscard]] double cpu_s() const { return static_cast<double>(std::clock() - cpu_start_) / CLOCKS_PER_SEC; }
  [[nodiscard]] double seconds(std::size_t phase) const { return seconds_[phase]; }
  /// The booked time (all phases); equals the wall time from the start to the last lap.
  [[nodiscard]] double total_s() const {
    double s = 0;
    for (double v : seconds_) s += v;
    return s;
  }
  [[nodiscard]] std::string summary(double simulated_s) const {
    const double total = total_s();
    std::string line = fmt::format("timing: wall_s={:.6g} simulated_s={:.6g} wall_per_simulated_s={:.6g} cpu_s={:.6g}",
                                   total, simulated_s, simulated_s > 0 ? total / simulated_s : 0.0, cpu_s());
    for (std::size_t k = 0; k < names_.size(); ++k)
      line += fmt::format(" {}_s={:.6g} {}_pct={:.3g}", names_[k], seconds_[k], names_[k],
                          total > 0 ? 100.0 * seconds_[k] / total : 0.0);
    return line;
  }

 private:
  using clock = std::chrono::steady_clock;
  std::vector<std::string> names_;
  std::vector<double> seconds_;
  clock::time_point start_, last_;
  std::clock_t cpu_start_;
};

}  // namespace kiln::log
