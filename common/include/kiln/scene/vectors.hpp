#pragma once
// Three-number scene values: points, velocities and directions, each checked in one place.
#include <array>
#include <string_view>

#include "kiln/scene/params.hpp"

namespace kiln {

using Vector3 = std::array<double, 3>;

/// A point [m]: three coordinates, each within quantity::coordinate_m.
Vector3 read_point(const Params& p, std::string_view key);
Vector3 read_point_or(const Params& p, std::string_view key, const Vector3& fallback);
/// A velocity [m/s]: three finite components whose magnitude lies within quantity::speed_m_per_s.
Vector3 read_velocity(const Params& p, std::string_view key);
Vector3 read_velocity_or(const Params& p, std::string_view key, const Vector3& fallback);
/// A direction: three finite numbers, not all zero (not normalised).
Vector3 read_direction(const Params& p, std::string_view key);

}  // namespace kiln
