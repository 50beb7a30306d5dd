#pragma once
// A running sum with Neumaier's compensation (Neumaier, ZAMM 54, 1974, 39-51; Higham, Accuracy and
// Stability of Numerical Algorithms, 2nd ed., algorithm 4.3 with the improvement of section 4.3):
// the rounding error of every addition is kept in a second double and added back at the end, so
// that the total of n terms is within about two roundings of the exact sum of the terms whatever
// n and whatever their order and signs (a plain sum drifts by up to n roundings). The books of a
// run add up millions of particles and windows with it (particles/src/runs/thermal_ledger).
#include <cmath>

namespace kiln {

class CompensatedSum {
 public:
  CompensatedSum() = default;
  /// A sum continued from what value_part() and compensation() gave (restart files).
  CompensatedSum(double value_part, double compensation) : sum_(value_part), compensation_(compensation) {}

  CompensatedSum& operator+=(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
    return *this;
  }
  CompensatedSum& operator-=(double x) { return *this += -x; }
  CompensatedSum& operator+=(const CompensatedSum& other) {
    *this += other.sum_;
    return *this += other.compensation_;
  }
  CompensatedSum& operator-=(const CompensatedSum& other) {
    *this -= other.sum_;
    return *this -= other.compensation_;
  }
  [[nodiscard]] double value() const { return sum_ + compensation_; }
  [[nodiscard]] double value_part() const { return sum_; }
  [[nodiscard]] double compensation() const { return compensation_; }

 private:
  double sum_ = 0, compensation_ = 0;
};

}  // namespace kiln
