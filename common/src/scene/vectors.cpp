#include "kiln/scene/vectors.hpp"

#include <cmath>
#include <fmt/format.h>

#include "kiln/scene/quantities.hpp"

namespace kiln {

namespace {

Vector3 three(const Params& p, std::string_view key, Range range) {
  const auto v = p.numbers(key, range, 3);
  return {v[0], v[1], v[2]};
}

double magnitude(const Vector3& v) { return std::hypot(v[0], v[1], v[2]); }

}  // namespace

Vector3 read_point(const Params& p, std::string_view key) { return three(p, key, quantity::coordinate_m); }

Vector3 read_point_or(const Params& p, std::string_view key, const Vector3& fallback) {
  return p.has(key) ? read_point(p, key) : fallback;
}

Vector3 read_velocity(const Params& p, std::string_view key) {
  const Vector3 v = three(p, key, Range::any());
  const double speed = magnitude(v);
  if (!quantity::speed_m_per_s.contains(speed))
    p.fail(key, fmt::format("a speed of {:g} m/s is out of range; expected {} m/s", speed,
                            quantity::speed_m_per_s.describe()));
  return v;
}

Vector3 read_velocity_or(const Params& p, std::string_view key, const Vector3& fallback) {
  return p.has(key) ? read_velocity(p, key) : fallback;
}

Vector3 read_direction(const Params& p, std::string_view key) {
  const Vector3 v = three(p, key, Range::any());
  if (!(magnitude(v) > 0)) p.fail(key, "a direction must not be zero; give a vector such as [0, 0, 1]");
  return v;
}

}  // namespace kiln
