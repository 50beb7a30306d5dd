#include "walls/mesh_wall.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/scene_vectors.hpp"
#include "kiln/io/text_numbers.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::particles::walls {

namespace {

// An STL the reader refuses: the message names what is wrong, read_stl adds the file.
struct BadStl : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "solid name / facet normal ... / outer loop / vertex x y z (x3) / endloop / endfacet / endsolid".
std::vector<Triangle> parse_ascii(const std::string& text) {
  std::istringstream in(text);
  std::vector<Triangle> tris;
  std::string word;
  Triangle t;
  std::size_t k = 0;
  while (in >> word) {
    if (word == "vertex") {
      if (k > 2) throw BadStl(fmt::format("facet {} has more than three vertices", tris.size() + 1));
      std::string c[3];
      in >> c[0] >> c[1] >> c[2];
      const auto x = parse_number(c[0]), y = parse_number(c[1]), z = parse_number(c[2]);
      if (!x || !y || !z)
        throw BadStl(fmt::format("vertex {} of facet {}: '{} {} {}' is not three numbers", k + 1, tris.size() + 1, c[0],
                                 c[1], c[2]));
      t.v[k++] = {*x, *y, *z};
    } else if (word == "endfacet") {
      if (k != 3) throw BadStl(fmt::format("facet {} has {} vertices, a triangle needs 3", tris.size() + 1, k));
      tris.push_back(t);
      k = 0;
    }
  }
  return tris;
}

// 80-byte header, uint32 triangle count, then 50 bytes per triangle (normal, 3 vertices as float32,
// a 2-byte attribute).
std::vector<Triangle> parse_binary(const std::string& data) {
  if (data.size() < 84)
    throw BadStl(fmt::format("it holds {} bytes: neither ASCII STL (solid ... endsolid) nor binary STL (84 bytes of "
                             "header at least)", data.size()));
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  const std::uint64_t needed = 84 + 50ull * n;
  if (data.size() < needed)
    throw BadStl(fmt::format("its header says {} triangles, which take {} bytes, but the file holds {} bytes: it is "
                             "truncated, or not an STL file", n, needed, data.size()));
  std::vector<Triangle> tris(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* rec = data.data() + 84 + 50ull * i + 12;  // skip the stored normal
    float f[9];
    std::memcpy(f, rec, sizeof f);
    for (int v = 0; v < 3; ++v)
      tris[i].v[static_cast<std::size_t>(v)] = {static_cast<double>(f[3 * v]), static_cast<double>(f[3 * v + 1]),
                                                static_cast<double>(f[3 * v + 2])};
  }
  return tris;
}

// Binary files may begin with "solid" too: such a file is binary when its size fits its count.
bool binary_size_fits(const std::string& data) {
  if (data.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4);
  return data.size() == 84 + 50ull * n;
}

std::vector<Triangle> parse_stl(const std::string& data) {
  const bool ascii = data.rfind("solid", 0) == 0 && data.find("endsolid") != std::string::npos;
  std::vector<Triangle> tris = ascii && !binary_size_fits(data) ? parse_ascii(data) : parse_binary(data);
  if (tris.empty()) throw BadStl("it holds no triangles");
  for (std::size_t k = 0; k < tris.size(); ++k)
    for (std::size_t v = 0; v < 3; ++v) {
      const Vec3& x = tris[k].v[v];
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
        throw BadStl(fmt::format("vertex {} of triangle {} is ({:g}, {:g}, {:g}): not finite", v + 1, k + 1, x.x, x.y, x.z));
    }
  const bool any_area = std::ranges::any_of(tris, [](const Triangle& t) {
    return dem::norm(dem::cross(t.v[1] - t.v[0], t.v[2] - t.v[0])) > 0;
  });
  if (!any_area) throw BadStl(fmt::format("all its {} triangles have zero area: there is no surface", tris.size()));
  return tris;
}

}  // namespace

std::vector<Triangle> read_stl(const std::filesystem::path& file) {
  if (std::filesystem::is_directory(file)) throw std::runtime_error(fmt::format("{} is a folder, not an STL file", file.string()));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open STL file " + file.string());
  std::stringstream buf;
  buf << in.rdbuf();
  try {
    return parse_stl(buf.str());
  } catch (const BadStl& e) {
    throw std::runtime_error(fmt::format("STL file {}: {}", file.string(), e.what()));
  }
}

Vec3 closest_point_on_triangle(const Triangle& t, const Vec3& p, int& feature) {
  // Ericson 2005, sec. 5.1.5: Voronoi regions of vertices, edges and face in turn.
  const Vec3 &a = t.v[0], &b = t.v[1], &c = t.v[2];
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dem::dot(ab, ap), d2 = dem::dot(ac, ap);
  feature = 2;
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = dem::dot(ab, bp), d4 = dem::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  feature = 1;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dem::dot(ab, cp), d6 = dem::dot(ac, cp);
  feature = 2;
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  feature = 1;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  feature = 0;
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

MeshWall::MeshWall(const Params& p) {
  // A relative path is relative to the scene file's folder.
  std::filesystem::path file = p.string("file");
  if (file.is_relative()) file = std::filesystem::absolute(p.location("file").file).parent_path() / file;
  try {
    tris_ = read_stl(file);
  } catch (const std::runtime_error& e) {
    p.fail("file", e.what());
  }
  const double scale = p.number_or("scale", 1.0, Range::positive());
  const Vec3 shift = dem::point_or(p, "translate_m", {});
  const Range place = quantity::coordinate_m;
  for (std::size_t k = 0; k < tris_.size(); ++k)
    for (std::size_t i = 0; i < 3; ++i) {
      Vec3& v = tris_[k].v[i];
      v = scale * v + shift;
      if (!place.contains(v.x) || !place.contains(v.y) || !place.contains(v.z))
        p.fail("file", fmt::format("STL file {}: vertex {} of triangle {} lies at ({:g}, {:g}, {:g}) m (scale = {:g}, "
                                   "translate_m included), beyond the scene's coordinates ({} m); is scale right (a "
                                   "file in mm needs scale = 0.001)?",
                                   file.string(), i + 1, k + 1, v.x, v.y, v.z, scale, place.describe()));
    }
  thermal = read_wall_thermal(p);
  build_bins();
}

MeshWall::MeshWall(std::vector<Triangle> triangles) : tris_(std::move(triangles)) { build_bins(); }

void MeshWall::build_bins() {
  normals_.clear();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  double edge_sum = 0;
  for (const auto& t : tris_) {
    normals_.push_back(dem::normalized(dem::cross(t.v[1] - t.v[0], t.v[2] - t.v[0])));
    for (const auto& v : t.v) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    edge_sum += dem::norm(t.v[1] - t.v[0]) + dem::norm(t.v[2] - t.v[1]) + dem::norm(t.v[0] - t.v[2]);
  }
  lo_ = lo;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-9});
  // Bins about as large as a mean edge, but not more than 64 per direction.
  bin_ = std::max(edge_sum / (3.0 * static_cast<double>(std::max<std::size_t>(tris_.size(), 1))), extent / 64.0);
  const double ext[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  for (int d = 0; d < 3; ++d) nb_[static_cast<std::size_t>(d)] = static_cast<int>(ext[d] / bin_) + 1;
  const auto nbins = static_cast<std::size_t>(nb_[0]) * nb_[1] * nb_[2];
  std::vector<std::vector<std::int32_t>> bins(nbins);
  auto index = [&](double c, int d, double o) {
    return std::clamp(static_cast<int>(std::floor((c - o) / bin_)), 0, nb_[static_cast<std::size_t>(d)] - 1);
  };
  for (std::size_t k = 0; k < tris_.size(); ++k) {
    const auto& t = tris_[k];
    const Vec3 a = t.v[0], b = t.v[1], c = t.v[2];
    const int x0 = index(std::min({a.x, b.x, c.x}), 0, lo_.x), x1 = index(std::max({a.x, b.x, c.x}), 0, lo_.x);
    const int y0 = index(std::min({a.y, b.y, c.y}), 1, lo_.y), y1 = index(std::max({a.y, b.y, c.y}), 1, lo_.y);
    const int z0 = index(std::min({a.z, b.z, c.z}), 2, lo_.z), z1 = index(std::max({a.z, b.z, c.z}), 2, lo_.z);
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
          bins[static_cast<std::size_t>(x + nb_[0] * (y + nb_[1] * z))].push_back(static_cast<std::int32_t>(k));
  }
  bin_start_.assign(nbins + 1, 0);
  bin_tris_.clear();
  for (std::size_t b = 0; b < nbins; ++b) {
    bin_tris_.insert(bin_tris_.end(), bins[b].begin(), bins[b].end());
    bin_start_[b + 1] = static_cast<std::int32_t>(bin_tris_.size());
  }
}

void MeshWall::candidates(const Vec3& x, double reach, std::vector<std::int32_t>& out) const {
  auto range = [&](double c, int d, double o, int& i0, int& i1) {
    const int n = nb_[static_cast<std::size_t>(d)];
    i0 = static_cast<int>(std::floor((c - reach - o) / bin_));
    i1 = static_cast<int>(std::floor((c + reach - o) / bin_));
    if (i1 < 0 || i0 >= n) return false;
    i0 = std::max(i0, 0);
    i1 = std::min(i1, n - 1);
    return true;
  };
  int x0, x1, y0, y1, z0, z1;
  if (!range(x.x, 0, lo_.x, x0, x1) || !range(x.y, 1, lo_.y, y0, y1) || !range(x.z, 2, lo_.z, z0, z1)) return;
  const std::size_t first = out.size();
  for (int z = z0; z <= z1; ++z)
    for (int y = y0; y <= y1; ++y)
      for (int xx = x0; xx <= x1; ++xx) {
        const auto b = static_cast<std::size_t>(xx + nb_[0] * (y + nb_[1] * z));
        for (std::int32_t k = bin_start_[b]; k < bin_start_[b + 1]; ++k) {
          const std::int32_t t = bin_tris_[static_cast<std::size_t>(k)];
          int feature = 0;
          const Vec3 q = closest_point_on_triangle(tris_[static_cast<std::size_t>(t)], x, feature);
          const Vec3 d = x - q;
          if (dem::dot(d, d) < reach * reach) out.push_back(t);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
}

void MeshWall::contacts(const Vec3& x, double r, std::span<const std::int32_t> elements,
                        std::span<WallContactPoint> out) const {
  std::vector<int> feature(elements.size());
  std::vector<Vec3> point(elements.size());
  for (std::size_t k = 0; k < elements.size(); ++k) {
    const auto t = static_cast<std::size_t>(elements[k]);
    point[k] = closest_point_on_triangle(tris_[t], x, feature[k]);
    const Vec3 d = x - point[k];
    const double dist = dem::norm(d);
    WallContactPoint c;
    c.distance = dist;
    // A centre on the surface itself (dist = 0) is pushed along the face normal.
    c.normal = dist > 0 ? d * (1.0 / dist) : normals_[t];
    c.touching = dist < r;
    out[k] = c;
  }
  // Drop edge/vertex contacts that lie on a touched face, and repeated edge/vertex points.
  const double tol = 1e-9 * std::max(r, 1e-12);
  for (std::size_t k = 0; k < elements.size(); ++k) {
    if (!out[k].touching || feature[k] == 0) continue;
    for (std::size_t q = 0; q < elements.size() && out[k].touching; ++q) {
      if (q == k || !out[q].touching) continue;
      if (feature[q] == 0) {
        const auto& tq = tris_[static_cast<std::size_t>(elements[q])];
        int f = 0;
        const Vec3 on = closest_point_on_triangle(tq, point[k], f);
        if (dem::norm(on - point[k]) < tol) out[k].touching = false;
      } else if (q < k && dem::norm(point[q] - point[k]) < tol) {
        out[k].touching = false;
      }
    }
  }
}

}  // namespace kiln::particles::walls
