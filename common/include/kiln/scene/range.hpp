#pragma once
// The interval a scene number must lie in, with the wording used in error messages.
//
// A scene number is finite: inf and nan are refused by every range (a scene holds no infinite time,
// temperature or size), also where the interval is open to one side ("a number > 0").
#include <limits>
#include <string>

namespace kiln {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static constexpr Range any() { return {}; }
  static constexpr Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static constexpr Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static constexpr Range closed(double a, double b) { return {a, b, false, false}; }
  static constexpr Range open(double a, double b) { return {a, b, true, true}; }
  static constexpr Range left_open(double a, double b) { return {a, b, true, false}; }
  static constexpr Range right_open(double a, double b) { return {a, b, false, true}; }
  static constexpr Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
  static constexpr Range above(double a) { return {a, std::numeric_limits<double>::infinity(), true, false}; }

  /// Finite and inside the interval.
  [[nodiscard]] bool contains(double x) const;
  /// "a number in (0, 1]" style text for error messages and generated docs.
  [[nodiscard]] std::string describe() const;
  /// The error text for a value outside: "value 2 is out of range; expected a number in [0, 1]", or
  /// "inf is not a finite number; expected ..." for inf and nan.
  [[nodiscard]] std::string refusal(double x) const;
};

}  // namespace kiln
