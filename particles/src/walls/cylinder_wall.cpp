#include "walls/cylinder_wall.hpp"

#include <algorithm>
#include <cmath>

#include "core/scene_vectors.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::particles::walls {

CylinderWall::CylinderWall(const Params& p, bool drum) {
  base_ = dem::point_of(p, "base_m");
  axis_ = dem::direction_of(p, "axis");
  radius_ = p.number("radius_m", quantity::length_m);
  length_ = p.number("length_m", quantity::length_m);
  // Two unit vectors across the axis (the baffle angles are measured from e1 towards e2).
  const Vec3 trial = std::abs(axis_.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  e1_ = dem::normalized(trial - dem::dot(trial, axis_) * axis_);
  e2_ = dem::cross(axis_, e1_);
  if (drum) {
    inner_ = true;
    caps_ = p.boolean_or("caps", true);
    omega_ = p.number("angular_velocity_rad_per_s");
    baffles_ = static_cast<int>(p.integer_or("baffles", 0, Range::closed(0, 64)));
    if (baffles_ > 0) {
      baffle_height_ = p.number("baffle_height_m", Range::open(0, radius_));
      baffle_thickness_ = p.number_or("baffle_thickness_m", 0.05 * baffle_height_, Range::positive());
      baffle_angle0_ = p.number_or("baffle_angle_rad", 0.0);
    }
  } else {
    inner_ = p.choice_or("side", "inner", {"inner", "outer"}) == "inner";
    caps_ = p.boolean_or("caps", false);
    if (caps_ && !inner_) p.fail("caps", "end caps are only available for side = \"inner\"");
  }
  thermal = read_wall_thermal(p);
}

WallContactPoint CylinderWall::contact(const Vec3& x, double r, std::int32_t element) const {
  WallContactPoint c;
  const Vec3 rel = x - base_;
  const double h = dem::dot(rel, axis_);
  const Vec3 radial = rel - h * axis_;
  const double rho = dem::norm(radial);
  const Vec3 u = rho > 0 ? radial * (1.0 / rho) : e1_;
  const Vec3 w = omega_ * axis_;
  c.wall_omega = w;
  if (element == lateral) {
    if (h < 0 || h > length_) return c;
    c.distance = inner_ ? radius_ - rho : rho - radius_;
    c.normal = inner_ ? -u : u;
    c.wall_velocity = surface_velocity(base_ + h * axis_ + radius_ * u);
  } else if (element == base_cap || element == top_cap) {
    if (rho > radius_) return c;
    const bool base = element == base_cap;
    c.distance = base ? h : length_ - h;
    c.normal = base ? axis_ : -axis_;
    c.wall_velocity = surface_velocity(x - c.distance * c.normal);
  } else {
    // Baffle k: a plate from radius R - height to R, thickness t, over the drum length.
    const double phi = baffle_angle0_ + angle_ + 2.0 * M_PI * (element - first_baffle) / baffles_;
    const Vec3 br = std::cos(phi) * e1_ + std::sin(phi) * e2_;
    const Vec3 bt = dem::cross(axis_, br);
    const double ur = dem::dot(rel, br), ut = dem::dot(rel, bt);
    const double half = 0.5 * baffle_thickness_;
    const double cr = std::clamp(ur, radius_ - baffle_height_, radius_), ct = std::clamp(ut, -half, half);
    const double ca = std::clamp(h, 0.0, length_);
    const Vec3 q = base_ + cr * br + ct * bt + ca * axis_;
    const Vec3 d = x - q;
    const double dist = dem::norm(d);
    if (dist > 0) {
      c.distance = dist;
      c.normal = d * (1.0 / dist);
    } else {  // centre inside the plate: push out through the nearer broad face
      c.distance = -(half - std::abs(ut));
      c.normal = ut >= 0 ? bt : -bt;
    }
    c.wall_velocity = surface_velocity(q);
  }
  c.touching = c.distance < r && c.distance > -r;
  return c;
}

bool CylinderWall::outside(const Vec3& x) const {
  const Vec3 r = x - base_;
  const double along = dem::dot(r, axis_);
  const double across = dem::norm(r - along * axis_);
  const bool in_length = along >= 0 && along <= length_;
  if (!inner_) return across < radius_ && in_length;  // inside the solid rod
  return across > radius_ || (caps_ && !in_length);
}

void CylinderWall::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  const int n = first_baffle + baffles_;
  for (std::int32_t e = 0; e < n; ++e) {
    if ((e == base_cap || e == top_cap) && !caps_) continue;
    // Baffles turn: list a baffle when the particle is within reach of the swept ring it occupies.
    if (e >= first_baffle) {
      const Vec3 rel = x - base_;
      const double h = dem::dot(rel, axis_);
      const double rho = dem::norm(rel - h * axis_);
      if (rho > radius_ - baffle_height_ - reach && h > -reach && h < length_ + reach) out.push_back(e);
      continue;
    }
    const auto c = contact(x, reach, e);
    if (c.touching) out.push_back(e);
  }
}

void CylinderWall::contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                            std::span<WallContactPoint> out) const {
  for (std::size_t k = 0; k < elements.size(); ++k) out[k] = contact(x, r, elements[k]);
}

}  // namespace kiln::particles::walls
