#include "kiln/log/progress.hpp"

#include <algorithm>
#include <spdlog/spdlog.h>

namespace kiln::log {

namespace {
double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

Progress::Progress(double end_time_s, std::string what, double interval_s)
    : end_time_s_(end_time_s), what_(std::move(what)), interval_s_(interval_s),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

double Progress::elapsed_s() const { return seconds_between(start_, std::chrono::steady_clock::now()); }

void Progress::update(double t_s, long windows) {
  if (seconds_between(last_, std::chrono::steady_clock::now()) >= interval_s_) report(t_s, windows);
}

void Progress::finish(double t_s, long windows) { report(t_s, windows); }

void Progress::continues_from(double t_s) { start_time_s_ = t_s; }

void Progress::report(double t_s, long windows) {
  last_ = std::chrono::steady_clock::now();
  const double wall = seconds_between(start_, last_);
  const double fraction = end_time_s_ > 0 ? t_s / end_time_s_ : 1.0;
  // The rate of this process (a continued run started at start_time_s_), never "-0.0 s" at the end.
  const double done_s = t_s - start_time_s_;
  const double left = done_s > 0 ? std::max(0.0, wall * (end_time_s_ - t_s) / done_s) : 0.0;
  spdlog::info("{}: t = {:.6g} s of {:.6g} s ({:.1f} %), {:.3g} windows/s, {:.1f} s elapsed, about {:.1f} s left",
               what_, t_s, end_time_s_, 100.0 * fraction, wall > 0 ? static_cast<double>(windows) / wall : 0.0, wall,
               left);
}

}  // namespace kiln::log
