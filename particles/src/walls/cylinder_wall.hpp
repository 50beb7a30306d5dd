#pragma once
// Finite cylinders: particles inside ("inner") or outside ("outer") the lateral surface, optional
// end caps, and the rotating drum: an inner cylinder turning at a constant rate about its axis
// with radial baffles (flights) that turn with it (rotary-drum seed, Fig. 4).
#include <vector>

#include "walls/wall.hpp"

namespace kiln::particles::walls {

class CylinderWall final : public Wall {
 public:
  /// `drum` selects the rotating drum keys (angular_velocity_rad_per_s, baffles, ...).
  CylinderWall(const Params& p, bool drum);
  void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const override;
  void contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                std::span<WallContactPoint> out) const override;
  void move_to(double t_s) override { angle_ = omega_ * t_s; }
  [[nodiscard]] double max_surface_speed() const override { return std::abs(omega_) * radius_; }
  [[nodiscard]] bool outside(const Vec3& x) const override;

  /// Element ids: 0 lateral surface, 1 base cap, 2 top cap, 3 + k baffle k.
  static constexpr std::int32_t lateral = 0, base_cap = 1, top_cap = 2, first_baffle = 3;

 private:
  [[nodiscard]] WallContactPoint contact(const Vec3& x, double r, std::int32_t element) const;
  [[nodiscard]] Vec3 surface_velocity(const Vec3& q) const { return dem::cross(omega_ * axis_, q - base_); }

  Vec3 base_, axis_, e1_, e2_;  // base centre, unit axis, two unit vectors across it
  double radius_ = 0, length_ = 0;
  bool inner_ = true, caps_ = false;
  double omega_ = 0, angle_ = 0;  // rotation rate [rad/s] and current angle [rad]
  int baffles_ = 0;
  double baffle_height_ = 0, baffle_thickness_ = 0, baffle_angle0_ = 0;
};

}  // namespace kiln::particles::walls
