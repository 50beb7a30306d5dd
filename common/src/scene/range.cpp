#include "kiln/scene/range.hpp"

#include <cmath>
#include <fmt/format.h>

namespace kiln {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above_lo = lo_open ? x > lo : x >= lo;
  const bool below_hi = hi_open ? x < hi : x <= hi;
  return above_lo && below_hi;
}

std::string Range::describe() const {
  const bool no_lo = std::isinf(lo);
  const bool no_hi = std::isinf(hi);
  if (no_lo && no_hi) return "a finite number";
  if (no_hi) return fmt::format("a number {} {:g}", lo_open ? ">" : ">=", lo);
  if (no_lo) return fmt::format("a number {} {:g}", hi_open ? "<" : "<=", hi);
  return fmt::format("a number in {}{:g}, {:g}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
}

std::string Range::refusal(double x) const {
  if (!std::isfinite(x)) return fmt::format("{} is not a finite number; expected {}", x, describe());
  return fmt::format("value {:g} is out of range; expected {}", x, describe());
}

}  // namespace kiln
