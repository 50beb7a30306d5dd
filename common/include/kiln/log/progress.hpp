#pragma once
// Progress of a long run on stderr: simulated time, windows per second and time left, at most
// every `interval_s` of wall time (and always at the end).
#include <chrono>
#include <string>

namespace kiln::log {

class Progress {
 public:
  Progress(double end_time_s, std::string what, double interval_s = 5.0);
  /// Reports that simulated time t_s was reached after `windows` windows.
  void update(double t_s, long windows);
  void finish(double t_s, long windows);
  /// A run continued from a restart at simulated time t_s: the time left is estimated from the
  /// progress since then.
  void continues_from(double t_s);
  [[nodiscard]] double elapsed_s() const;

 private:
  void report(double t_s, long windows);
  double end_time_s_;
  std::string what_;
  double interval_s_;
  double start_time_s_ = 0.0;  // s, simulated time this process started from
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace kiln::log
