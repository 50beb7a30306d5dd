#pragma once
// The interval a scene number must lie in, with the wording used in error messages.
#include <limits>
#include <string>

namespace kiln {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range left_open(double a, double b) { return {a, b, true, false}; }
  static Range right_open(double a, double b) { return {a, b, false, true}; }
  static Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
  static Range above(double a) { return {a, std::numeric_limits<double>::infinity(), true, false}; }

  [[nodiscard]] bool contains(double x) const;
  /// "a number in (0, 1]" style text for error messages and generated docs.
  [[nodiscard]] std::string describe() const;
};

}  // namespace kiln
