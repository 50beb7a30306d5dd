#pragma once
// Flat walls: an infinite plane, and an axis-aligned box of six inward planes (with open faces).
#include <array>

#include "walls/wall.hpp"

namespace kiln::particles::walls {

/// One-sided infinite plane: particles live on the side the normal points to.
class PlaneWall final : public Wall {
 public:
  explicit PlaneWall(const Params& p);
  [[nodiscard]] bool outside(const Vec3& x) const override;
  PlaneWall(const Vec3& point, const Vec3& normal);
  void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const override;
  void contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                std::span<WallContactPoint> out) const override;

 private:
  Vec3 point_, normal_;
};

/// The inside of an axis-aligned box; faces named x-, x+, y-, y+, z-, z+ may be left open.
class BoxWall final : public Wall {
 public:
  explicit BoxWall(const Params& p);
  [[nodiscard]] bool outside(const Vec3& x) const override;
  void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const override;
  void contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                std::span<WallContactPoint> out) const override;

 private:
  Vec3 lo_, hi_;
  std::array<bool, 6> closed_{true, true, true, true, true, true};
};

}  // namespace kiln::particles::walls
