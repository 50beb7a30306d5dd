#include "insertion/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace kiln::particles::insertion {

namespace {

Vec3 vec3(const Params& p, std::string_view key) {
  const auto v = p.numbers(key, Range::any(), 3);
  return {v[0], v[1], v[2]};
}

Vec3 vec3_or(const Params& p, std::string_view key, Vec3 fallback) {
  const auto v = p.numbers_or(key, {fallback.x, fallback.y, fallback.z}, Range::any(), 3);
  return {v[0], v[1], v[2]};
}

StartState read_start(const Params& p) {
  StartState s;
  s.velocity = vec3_or(p, "velocity_m_per_s", {});
  s.omega = vec3_or(p, "angular_velocity_rad_per_s", {});
  s.temperature_K = p.number_or("temperature_K", 293.15, Range::positive());
  s.moisture_dry_basis = p.number_or("moisture_dry_basis", 0.0, Range::non_negative());
  return s;
}

Region read_region(const Params& p) {
  const auto t = p.table("region");
  Region r;
  const std::string shape = t.choice("shape", {"box", "cylinder"});
  if (shape == "box") {
    r.lo = vec3(t, "min_m");
    r.hi = vec3(t, "max_m");
    if (!(r.lo.x < r.hi.x && r.lo.y < r.hi.y && r.lo.z < r.hi.z)) t.fail("max_m", "every component must exceed min_m");
  } else {
    r.cylinder = true;
    r.base = vec3(t, "base_m");
    r.axis = dem::normalized(vec3(t, "axis"));
    r.radius = t.number("radius_m", Range::positive());
    r.length = t.number("length_m", Range::positive());
  }
  t.reject_unread_keys();
  return r;
}

double sphere_mass(double density, double d) { return density * M_PI * d * d * d / 6.0; }

std::string save_rng(const std::mt19937_64& rng) {
  std::ostringstream o;
  o << rng;
  return o.str();
}
void load_rng(std::mt19937_64& rng, const std::string& s) {
  std::istringstream i(s);
  i >> rng;
}

// Cells of side h keyed by integer coordinates, for overlap checks while placing.
struct HashGrid {
  double h;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  std::vector<std::pair<Vec3, double>> spheres;
  [[nodiscard]] std::int64_t key(int i, int j, int k) const {
    return (static_cast<std::int64_t>(i) * 73856093) ^ (static_cast<std::int64_t>(j) * 19349663) ^
           (static_cast<std::int64_t>(k) * 83492791);
  }
  [[nodiscard]] int idx(double c) const { return static_cast<int>(std::floor(c / h)); }
  void add(const Vec3& x, double r) {
    cells[key(idx(x.x), idx(x.y), idx(x.z))].push_back(spheres.size());
    spheres.emplace_back(x, r);
  }
  [[nodiscard]] bool free(const Vec3& x, double r) const {
    const int i = idx(x.x), j = idx(x.y), k = idx(x.z);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          const auto it = cells.find(key(i + a, j + b, k + c));
          if (it == cells.end()) continue;
          for (std::size_t s : it->second) {
            const Vec3 d = spheres[s].first - x;
            const double rr = spheres[s].second + r;
            if (dem::dot(d, d) < rr * rr) return false;
          }
        }
    return true;
  }
};

}  // namespace

Vec3 Region::sample(double r, std::mt19937_64& rng) const {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (!cylinder) {
    return {lo.x + r + u(rng) * (hi.x - lo.x - 2 * r), lo.y + r + u(rng) * (hi.y - lo.y - 2 * r),
            lo.z + r + u(rng) * (hi.z - lo.z - 2 * r)};
  }
  const Vec3 trial = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = dem::normalized(trial - dem::dot(trial, axis) * axis), e2 = dem::cross(axis, e1);
  const double rho = (radius - r) * std::sqrt(u(rng)), phi = 2 * M_PI * u(rng);
  const double h = r + u(rng) * (length - 2 * r);
  return base + h * axis + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2;
}

double Region::volume() const {
  return cylinder ? M_PI * radius * radius * length : (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
}

std::vector<Vec3> pack_spheres(const Region& region, const std::vector<double>& radii,
                               const std::vector<std::pair<Vec3, double>>& existing, std::mt19937_64& rng,
                               int max_attempts) {
  const double r_max = radii.empty() ? 0.0 : *std::max_element(radii.begin(), radii.end());
  double r_all = r_max;
  for (const auto& e : existing) r_all = std::max(r_all, e.second);
  HashGrid grid{2.0 * std::max(r_all, 1e-12), {}, {}};
  for (const auto& e : existing) grid.add(e.first, e.second);
  std::vector<Vec3> placed;
  for (double r : radii) {
    bool ok = false;
    for (int a = 0; a < max_attempts && !ok; ++a) {
      const Vec3 x = region.sample(r, rng);
      if (grid.free(x, r)) {
        grid.add(x, r);
        placed.push_back(x);
        ok = true;
      }
    }
    if (!ok) break;
  }
  return placed;
}

Pack::Pack(const Params& p) {
  region_ = read_region(p);
  count_ = p.integer("count", Range::at_least(1));
  at_s_ = p.number_or("time_s", 0.0, Range::non_negative());
  diameter_ = Distribution::from_scene(p, "diameter_m", Range::positive());
  rng_.seed(static_cast<std::uint64_t>(p.integer_or("seed", 12345, Range::non_negative())));
  start_ = read_start(p);
  where_ = p.location("count");
}

std::vector<std::size_t> Pack::insert(dem::DemSystem& dem, double t, double dt) {
  if (done_ || t + dt < at_s_) return {};
  done_ = true;
  std::vector<double> radii(static_cast<std::size_t>(count_));
  for (auto& r : radii) r = 0.5 * diameter_.sample(rng_);
  std::sort(radii.begin(), radii.end(), std::greater<>());  // large ones first pack more easily
  std::vector<std::pair<Vec3, double>> existing;
  for (std::size_t i = 0; i < dem.size(); ++i) existing.emplace_back(dem.position(i), dem.radius(i));
  const auto centres = pack_spheres(region_, radii, existing, rng_);
  if (centres.size() < radii.size()) {
    double v = 0;
    for (double r : radii) v += 4.0 / 3.0 * M_PI * r * r * r;
    throw SceneError(where_, "[[insertion]] count: placed only " + std::to_string(centres.size()) + " of " +
                         std::to_string(radii.size()) + " particles without overlap (solid fraction " +
                         std::to_string(v / region_.volume()) + " of the region); enlarge the region");
  }
  std::vector<std::size_t> added;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const double d = 2 * radii[k], m = sphere_mass(density_, d);
    added.push_back(dem.add({centres[k], start_.velocity, start_.omega, radii[k], m, start_.temperature_K}));
    inserted_kg_ += m;
  }
  return added;
}

std::string Pack::random_state() const { return save_rng(rng_) + (done_ ? " done" : " pending"); }
void Pack::set_random_state(const std::string& s) {
  load_rng(rng_, s.substr(0, s.rfind(' ')));
  done_ = s.ends_with("done");
}

MassInlet::MassInlet(const Params& p) {
  origin_ = vec3(p, "origin_m");
  edge1_ = vec3(p, "edge1_m");
  edge2_ = vec3(p, "edge2_m");
  normal_ = dem::normalized(dem::cross(edge1_, edge2_));
  if (dem::norm(normal_) == 0) p.fail("edge2_m", "the two edges must not be parallel");
  rate_kg_per_s_ = p.number("mass_rate_kg_per_s", Range::positive());
  start_s_ = p.number_or("start_s", 0.0, Range::non_negative());
  stop_s_ = p.number_or("stop_s", 1e300, Range::above(start_s_));
  diameter_ = Distribution::from_scene(p, "diameter_m", Range::positive());
  rng_.seed(static_cast<std::uint64_t>(p.integer_or("seed", 12345, Range::non_negative())));
  start_ = read_start(p);
  if (dem::dot(start_.velocity, normal_) <= 0)
    p.fail("velocity_m_per_s", "must point through the face along edge1 x edge2 (the inflow side)");
  next_diameter_ = diameter_.sample(rng_);
}

std::vector<std::size_t> MassInlet::insert(dem::DemSystem& dem, double t, double dt) {
  const double a = std::max(t, start_s_), b = std::min(t + dt, stop_s_);
  if (b > a) budget_kg_ += rate_kg_per_s_ * (b - a);
  std::vector<std::size_t> added;
  if (budget_kg_ < sphere_mass(density_, next_diameter_)) return added;
  // Particles near the face may block a new one: gather them once.
  const double reach = 2.0 * diameter_.upper_bound();
  std::vector<std::pair<Vec3, double>> near;
  for (std::size_t i = 0; i < dem.size(); ++i) {
    const double h = dem::dot(dem.position(i) - origin_, normal_);
    if (h > -reach && h < 2 * reach) near.emplace_back(dem.position(i), dem.radius(i));
  }
  HashGrid grid{std::max(reach, 1e-9), {}, {}};
  for (const auto& e : near) grid.add(e.first, e.second);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (budget_kg_ >= sphere_mass(density_, next_diameter_)) {
    const double r = 0.5 * next_diameter_;
    bool placed = false;
    for (int attempt = 0; attempt < 50 && !placed; ++attempt) {
      // A random point of the face; the sphere sits just inside it, on the inflow side.
      const Vec3 x = origin_ + u(rng_) * edge1_ + u(rng_) * edge2_ + r * normal_;
      if (!grid.free(x, r)) continue;
      const double m = sphere_mass(density_, next_diameter_);
      added.push_back(dem.add({x, start_.velocity, start_.omega, r, m, start_.temperature_K}));
      grid.add(x, r);
      budget_kg_ -= m;
      inserted_kg_ += m;
      next_diameter_ = diameter_.sample(rng_);
      placed = true;
    }
    if (!placed) break;  // the face is crowded: the mass stays owed to the next step
  }
  return added;
}

std::string MassInlet::random_state() const {
  std::ostringstream o;
  o.precision(17);
  o << budget_kg_ << ' ' << next_diameter_ << ' ' << inserted_kg_ << ' ' << save_rng(rng_);
  return o.str();
}
void MassInlet::set_random_state(const std::string& s) {
  std::istringstream i(s);
  i >> budget_kg_ >> next_diameter_ >> inserted_kg_;
  i >> rng_;
}

namespace {
const ModelEntry<Inserter> kTypes[] = {
    {"pack", "random sequential addition without overlap (then settle under gravity)",
     "region = {shape = \"box\", min_m, max_m} or {shape = \"cylinder\", base_m, axis, radius_m, length_m}; "
     "count; diameter_m (number or distribution table); time_s (0); seed; velocity_m_per_s; "
     "angular_velocity_rad_per_s; temperature_K (293.15); moisture_dry_basis (0)",
     "type = \"pack\"\ncount = 100\ndiameter_m = 0.004\nregion = {shape = \"box\", min_m = [0, 0, 0], max_m = [0.05, 0.05, 0.1]}",
     make<Pack, Inserter>},
    {"inlet", "mass flow through a rectangular face",
     "origin_m, edge1_m, edge2_m [m, 3] (the face; particles enter along edge1 x edge2); mass_rate_kg_per_s; "
     "velocity_m_per_s; diameter_m; start_s (0); stop_s (never); seed; temperature_K; moisture_dry_basis",
     "type = \"inlet\"\norigin_m = [0, 0, 0.1]\nedge1_m = [0.05, 0, 0]\nedge2_m = [0, -0.05, 0]\n"
     "mass_rate_kg_per_s = 0.01\nvelocity_m_per_s = [0, 0, -0.5]\ndiameter_m = 0.004",
     make<MassInlet, Inserter>},
};
}  // namespace

std::span<const ModelEntry<Inserter>> insertion_types() { return kTypes; }

}  // namespace kiln::particles::insertion
