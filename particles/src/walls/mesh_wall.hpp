#pragma once
// Triangle-mesh walls read from STL (ASCII or binary): silos, hoppers, chutes and inlets.
// Two-sided: a sphere touches a triangle where its centre is closer than its radius to the
// triangle's closest point (Ericson, "Real-Time Collision Detection" 2005, sec. 5.1.5). Where a
// sphere touches a face, the edge and vertex contacts of neighbouring triangles that lie on that
// face are dropped, and contacts at the same edge or vertex point count once, so a sphere rolling
// over a flat tessellated floor feels one contact.
#include <array>
#include <filesystem>
#include <vector>

#include "walls/wall.hpp"

namespace kiln::particles::walls {

struct Triangle {
  std::array<Vec3, 3> v;
};

/// Reads an STL file; ASCII when it parses as "solid ... facet ... endsolid", binary otherwise.
/// Throws std::runtime_error naming the file on a malformed or empty file.
std::vector<Triangle> read_stl(const std::filesystem::path& file);

/// Closest point of triangle t to p; `feature` is 0 inside the face, 1 on an edge, 2 at a vertex.
Vec3 closest_point_on_triangle(const Triangle& t, const Vec3& p, int& feature);

class MeshWall final : public Wall {
 public:
  explicit MeshWall(const Params& p);
  explicit MeshWall(std::vector<Triangle> triangles);
  void candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const override;
  void contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                std::span<WallContactPoint> out) const override;
  [[nodiscard]] std::size_t triangles() const noexcept { return tris_.size(); }

 private:
  void build_bins();

  std::vector<Triangle> tris_;
  std::vector<Vec3> normals_;
  // Uniform bins over the mesh's bounding box: triangles overlapping each bin.
  Vec3 lo_;
  double bin_ = 1;
  std::array<int, 3> nb_{1, 1, 1};
  std::vector<std::int32_t> bin_start_, bin_tris_;
};

}  // namespace kiln::particles::walls
