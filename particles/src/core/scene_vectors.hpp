#pragma once
// Points, velocities and directions of a scene table as DEM vectors, checked by the shared readers
// of kiln/scene/vectors.hpp (coordinates within quantity::coordinate_m, speeds within
// quantity::speed_m_per_s, directions not zero).
#include "core/vec3.hpp"
#include "kiln/scene/vectors.hpp"

namespace kiln::particles::dem {

inline Vec3 to_vec3(const Vector3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 point_of(const Params& p, std::string_view key) { return to_vec3(read_point(p, key)); }
inline Vec3 point_or(const Params& p, std::string_view key, const Vec3& fallback) {
  return to_vec3(read_point_or(p, key, {fallback.x, fallback.y, fallback.z}));
}
inline Vec3 velocity_or(const Params& p, std::string_view key, const Vec3& fallback) {
  return to_vec3(read_velocity_or(p, key, {fallback.x, fallback.y, fallback.z}));
}
/// A unit vector along the scene's direction.
inline Vec3 direction_of(const Params& p, std::string_view key) { return normalized(to_vec3(read_direction(p, key))); }

}  // namespace kiln::particles::dem
