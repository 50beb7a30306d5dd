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
  [[nodiscard]] double elapsed_s() const;

 private:
  void report(double t_s, long windows);
  double end_time_s_;
  std::string what_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace kiln::log
