#include "walls/plane_walls.hpp"

#include <algorithm>
#include <sstream>
#include <string>

namespace kiln::particles::walls {

namespace {

Vec3 vec_of(const Params& p, std::string_view key) {
  const auto v = p.numbers(key, Range::any(), 3);
  return {v[0], v[1], v[2]};
}

constexpr const char* kFaces[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};

// Face f of a box: a point on it and its inward normal.
std::pair<Vec3, Vec3> face(const Vec3& lo, const Vec3& hi, int f) {
  const int d = f / 2;
  const bool upper = f % 2 == 1;
  Vec3 n{};
  (d == 0 ? n.x : d == 1 ? n.y : n.z) = upper ? -1.0 : 1.0;
  return {upper ? hi : lo, n};
}

}  // namespace

PlaneWall::PlaneWall(const Params& p) : PlaneWall(vec_of(p, "point_m"), vec_of(p, "normal")) {
  if (dem::norm(vec_of(p, "normal")) == 0.0) p.fail("normal", "the normal must not be the zero vector");
  thermal = read_wall_thermal(p);
}

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : point_(point), normal_(dem::normalized(normal)) {}

void PlaneWall::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  const double d = dem::dot(x - point_, normal_);
  if (d < reach && d > -reach) out.push_back(0);
}

void PlaneWall::contacts(const Vec3& x, double r, std::span<const std::int32_t>,
                         std::span<WallContactPoint> out) const {
  out[0] = plane_contact(point_, normal_, x, r);
}

BoxWall::BoxWall(const Params& p) : lo_(vec_of(p, "min_m")), hi_(vec_of(p, "max_m")) {
  if (!(lo_.x < hi_.x && lo_.y < hi_.y && lo_.z < hi_.z)) p.fail("max_m", "every component must exceed min_m");
  // open = "z+" or "x-, z+": faces without a wall (e.g. an open top).
  std::string open = p.string_or("open", "");
  std::replace(open.begin(), open.end(), ',', ' ');
  std::istringstream words(open);
  for (std::string w; words >> w;) {
    const auto it = std::find_if(std::begin(kFaces), std::end(kFaces), [&](const char* f) { return w == f; });
    if (it == std::end(kFaces)) p.fail("open", "unknown face '" + w + "'; valid: x-, x+, y-, y+, z-, z+");
    closed_[static_cast<std::size_t>(it - std::begin(kFaces))] = false;
  }
  thermal = read_wall_thermal(p);
}

void BoxWall::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  for (int f = 0; f < 6; ++f) {
    if (!closed_[static_cast<std::size_t>(f)]) continue;
    const auto [pt, n] = face(lo_, hi_, f);
    const double d = dem::dot(x - pt, n);
    if (d < reach && d > -reach) out.push_back(f);
  }
}

void BoxWall::contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                       std::span<WallContactPoint> out) const {
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const auto [pt, n] = face(lo_, hi_, elements[k]);
    out[k] = plane_contact(pt, n, x, r);
  }
}

}  // namespace kiln::particles::walls
