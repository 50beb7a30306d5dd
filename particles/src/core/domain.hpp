#pragma once
// The periodic box of a DEM run: particles that leave a periodic side re-enter at the opposite one,
// and contacts across it use the nearest image. Non-periodic directions are unbounded here (walls
// bound them).
#include <array>
#include <cmath>
#include <cstdint>

#include "core/vec3.hpp"

namespace kiln::particles::dem {

struct Domain {
  Vec3 lo, hi;                                // box corners [m] (only periodic directions matter)
  std::array<bool, 3> periodic{false, false, false};

  [[nodiscard]] bool any_periodic() const noexcept { return periodic[0] || periodic[1] || periodic[2]; }
  [[nodiscard]] double length(int d) const noexcept { return component(hi, d) - component(lo, d); }
  static double component(const Vec3& v, int d) noexcept { return d == 0 ? v.x : (d == 1 ? v.y : v.z); }

  /// Image code 0..26 for shifts (-1, 0, +1) per direction; 13 is "no shift".
  static constexpr std::uint8_t no_image = 13;
  [[nodiscard]] Vec3 image_shift(std::uint8_t code) const noexcept {
    const int sx = code % 3 - 1, sy = (code / 3) % 3 - 1, sz = code / 9 - 1;
    return {sx * length(0), sy * length(1), sz * length(2)};
  }
  static std::uint8_t image_code(int sx, int sy, int sz) noexcept {
    return static_cast<std::uint8_t>((sx + 1) + 3 * (sy + 1) + 9 * (sz + 1));
  }
  /// Wraps a coordinate into [lo, hi) along periodic direction d.
  [[nodiscard]] double wrap(double c, int d) const noexcept {
    const double l = component(lo, d), len = length(d);
    double w = c - len * std::floor((c - l) / len);
    if (w >= l + len) w -= len;
    return w;
  }
};

}  // namespace kiln::particles::dem
