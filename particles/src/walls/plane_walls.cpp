#include "walls/plane_walls.hpp"

#include <algorithm>
#include <sstream>
#include <string>

#include "core/scene_vectors.hpp"

namespace kiln::particles::walls {

namespace {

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

PlaneWall::PlaneWall(const Params& p) : PlaneWall(dem::point_of(p, "point_m"), dem::direction_of(p, "normal")) {
  thermal = read_wall_thermal(p);
}

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : point_(point), normal_(dem::normalized(normal)) {}

bool PlaneWall::outside(const Vec3& x) const { return dem::dot(x - point_, normal_) < 0; }

void PlaneWall::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  const double d = dem::dot(x - point_, normal_);
  if (d < reach && d > -reach) out.push_back(0);
}

void PlaneWall::contacts(const Vec3& x, double r, std::span<const std::int32_t>,
                         std::span<WallContactPoint> out) const {
  out[0] = plane_contact(point_, normal_, x, r);
}

BoxWall::BoxWall(const Params& p) : lo_(dem::point_of(p, "min_m")), hi_(dem::point_of(p, "max_m")) {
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

bool BoxWall::outside(const Vec3& x) const {
  const double c[3] = {x.x, x.y, x.z}, lo[3] = {lo_.x, lo_.y, lo_.z}, hi[3] = {hi_.x, hi_.y, hi_.z};
  for (std::size_t d = 0; d < 3; ++d)
    if ((closed_[2 * d] && c[d] < lo[d]) || (closed_[2 * d + 1] && c[d] > hi[d])) return true;
  return false;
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
