#include "insertion/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "core/scene_vectors.hpp"
#include "kiln/io/text_numbers.hpp"
#include "kiln/scene/quantities.hpp"

namespace kiln::particles::insertion {

namespace {

StartState read_start(const Params& p) {
  StartState s;
  s.velocity = dem::velocity_or(p, "velocity_m_per_s", {});
  const auto omega = p.numbers_or("angular_velocity_rad_per_s", {0, 0, 0}, Range::any(), 3);
  s.omega = {omega[0], omega[1], omega[2]};
  s.temperature_K = p.number_or("temperature_K", 293.15, quantity::temperature_K);
  s.moisture_dry_basis = p.number_or("moisture_dry_basis", 0.0, Range::non_negative());
  s.moisture_where = p.location("moisture_dry_basis");
  return s;
}

Region read_region(const Params& p) {
  const auto t = p.table("region");
  Region r;
  const std::string shape = t.choice("shape", {"box", "cylinder"});
  if (shape == "box") {
    r.lo = dem::point_of(t, "min_m");
    r.hi = dem::point_of(t, "max_m");
    if (!(r.lo.x < r.hi.x && r.lo.y < r.hi.y && r.lo.z < r.hi.z)) t.fail("max_m", "every component must exceed min_m");
  } else {
    r.cylinder = true;
    r.base = dem::point_of(t, "base_m");
    r.axis = dem::direction_of(t, "axis");
    r.radius = t.number("radius_m", quantity::length_m);
    r.length = t.number("length_m", quantity::length_m);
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

// The first wall that a particle centred at x would be outside of, or nullptr.
const walls::Wall* wall_outside(const std::vector<std::unique_ptr<walls::Wall>>& walls, const Vec3& x) {
  for (const auto& w : walls)
    if (w->outside(x)) return w.get();
  return nullptr;
}

[[noreturn]] void refuse_outside(const SourceWhere& where, const std::string& what, const walls::Wall& wall,
                                 const Vec3& x) {
  throw SceneError(where, fmt::format("{} at ({:g}, {:g}, {:g}) m, outside {}: particles placed there are outside "
                                      "the walls; move them inside", what, x.x, x.y, x.z, wall.label));
}

// Random sequential addition of discs on a plane jams at 0.547 of its area covered (Feder, J. Theor.
// Biol. 87 (1980) 237; Hinrichsen, Feder & Jossang, J. Stat. Phys. 44 (1986) 793).
constexpr double disc_jamming_coverage = 0.547;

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
  count_ = p.integer("count", quantity::particle_count);
  at_s_ = p.number_or("time_s", 0.0, quantity::time_s);
  diameter_ = Distribution::from_scene(p, "diameter_m", quantity::particle_diameter_m);
  rng_.seed(static_cast<std::uint64_t>(p.integer_or("seed", 12345, Range::non_negative())));
  start_ = read_start(p);
  where_ = p.location("count");
  region_where_ = p.location("region");
}

void Pack::check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const {
  const Vec3 centre = region_.cylinder ? region_.base + 0.5 * region_.length * region_.axis : 0.5 * (region_.lo + region_.hi);
  if (const auto* w = wall_outside(walls, centre)) refuse_outside(region_where_, "[[insertion]] region: its centre is", *w, centre);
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
  std::size_t outside = 0;
  const walls::Wall* wall = nullptr;
  Vec3 first;
  for (const Vec3& x : centres)
    if (const auto* w = wall_outside(dem.walls(), x)) {
      if (outside++ == 0) wall = w, first = x;
    }
  if (wall)
    refuse_outside(region_where_, fmt::format("[[insertion]] region: {} of the {} packed particles lie there, the "
                                              "first", outside, centres.size()), *wall, first);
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
  origin_ = dem::point_of(p, "origin_m");
  edge1_ = dem::point_of(p, "edge1_m");
  edge2_ = dem::point_of(p, "edge2_m");
  normal_ = dem::normalized(dem::cross(edge1_, edge2_));
  if (dem::norm(normal_) == 0) p.fail("edge2_m", "the two edges must not be parallel");
  rate_kg_per_s_ = p.number("mass_rate_kg_per_s", Range::positive());
  start_s_ = p.number_or("start_s", 0.0, quantity::time_s);
  stop_s_ = p.number_or("stop_s", 1e300, Range::left_open(start_s_, quantity::time_s.hi));
  diameter_ = Distribution::from_scene(p, "diameter_m", quantity::particle_diameter_m);
  rng_.seed(static_cast<std::uint64_t>(p.integer_or("seed", 12345, Range::non_negative())));
  start_ = read_start(p);
  if (dem::dot(start_.velocity, normal_) <= 0)
    p.fail("velocity_m_per_s", "must point through the face along edge1 x edge2 (the inflow side)");
  next_diameter_ = diameter_.sample(rng_);
  rate_where_ = p.location("mass_rate_kg_per_s");
  origin_where_ = p.location("origin_m");
}

// The particles leave the face at their normal speed; the densest layer random placement makes
// covers disc_jamming_coverage of the face, and a layer of spheres of diameter d holds 2/3 d of solid
// per unit area, which clears the face in d / v_n: at most rho A v_n (2/3) coverage, whatever d.
double MassInlet::max_rate_kg_per_s() const {
  const double area = dem::norm(dem::cross(edge1_, edge2_));
  return density_ * area * dem::dot(start_.velocity, normal_) * 2.0 / 3.0 * disc_jamming_coverage;
}

void MassInlet::set_density(double density_kg_per_m3) {
  Inserter::set_density(density_kg_per_m3);
  const double most = max_rate_kg_per_s();
  if (rate_kg_per_s_ > most)
    throw SceneError(rate_where_, fmt::format(
        "[[insertion]] mass_rate_kg_per_s: {:g} kg/s is more than the inlet can insert: particles of {:g} kg/m3 leaving "
        "its face of {:.4g} m2 at {:.4g} m/s carry at most {:.4g} kg/s (a layer as dense as random placement packs, "
        "0.547 of the face, moving on by its thickness); lower the rate or enlarge the face or the speed",
        rate_kg_per_s_, density_kg_per_m3, dem::norm(dem::cross(edge1_, edge2_)), dem::dot(start_.velocity, normal_), most));
}

void MassInlet::check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const {
  const Vec3 centre = origin_ + 0.5 * (edge1_ + edge2_) + 0.5 * diameter_.mean() * normal_;
  if (const auto* w = wall_outside(walls, centre)) refuse_outside(origin_where_, "[[insertion]] the inlet face's centre is", *w, centre);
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

// The columns a particle file may have, and which are required.
constexpr const char* kFileColumns[] = {"x_m", "y_m", "z_m", "diameter_m", "vx_m_per_s", "vy_m_per_s", "vz_m_per_s",
                                        "temperature_K", "moisture_dry_basis"};

// One value of a file row, checked against its range; `what` names the column.
double checked(const Params& p, const std::string& file, std::size_t line, const char* what, double v, const Range& r) {
  if (!r.contains(v))
    p.fail("file", fmt::format("{}: line {}: {} = {:g} is {}; expected {}", file, line, what, v,
                               std::isfinite(v) ? "out of range" : "not finite", r.describe()));
  return v;
}

}  // namespace

FromFile::FromFile(const Params& p) : where_(p.location("file")) {
  at_s_ = p.number_or("time_s", 0.0, quantity::time_s);
  start_ = read_start(p);
  const bool has_diameter = p.has("diameter_m");
  const double scene_diameter_m = has_diameter ? p.number("diameter_m", quantity::particle_diameter_m) : 0.0;
  std::filesystem::path file = p.string("file");
  if (file.is_relative()) file = std::filesystem::path(where_.file).parent_path() / file;
  file_ = file.string();
  std::ifstream in(file);
  if (!in) p.fail("file", fmt::format("cannot open {}", file_));
  std::string line;
  std::vector<int> column;  // index into kFileColumns of each column of the file
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    const auto words = split_words(line);
    if (words.empty()) continue;
    if (column.empty()) {  // the header names the columns
      for (const auto& w : words) {
        const auto it = std::find_if(std::begin(kFileColumns), std::end(kFileColumns), [&](const char* c) { return w == c; });
        if (it == std::end(kFileColumns))
          p.fail("file", fmt::format("{}: line {}: unknown column '{}'; the columns are x_m, y_m, z_m, diameter_m, "
                                     "vx_m_per_s, vy_m_per_s, vz_m_per_s, temperature_K, moisture_dry_basis",
                                     file_, number, w.substr(0, 40)));
        column.push_back(static_cast<int>(it - std::begin(kFileColumns)));
      }
      for (int need : {0, 1, 2})
        if (std::ranges::find(column, need) == column.end())
          p.fail("file", fmt::format("{}: the header has no column {}", file_, kFileColumns[need]));
      if (!has_diameter && std::ranges::find(column, 3) == column.end())
        p.fail("file", fmt::format("{}: no diameter_m column and no diameter_m key", file_));
      continue;
    }
    if (words.size() != column.size())
      p.fail("file", fmt::format("{}: line {} has {} values, the header {} columns", file_, number, words.size(), column.size()));
    Row r{{}, start_.velocity, scene_diameter_m, start_.temperature_K, start_.moisture_dry_basis, number};
    for (std::size_t k = 0; k < words.size(); ++k) {
      const auto v = parse_number(words[k]);
      const char* name = kFileColumns[column[k]];
      if (!v) p.fail("file", fmt::format("{}: line {}: {} '{}' is not a number", file_, number, name, words[k].substr(0, 40)));
      switch (column[k]) {
        case 0: r.position.x = checked(p, file_, number, name, *v, quantity::coordinate_m); break;
        case 1: r.position.y = checked(p, file_, number, name, *v, quantity::coordinate_m); break;
        case 2: r.position.z = checked(p, file_, number, name, *v, quantity::coordinate_m); break;
        case 3: r.diameter_m = checked(p, file_, number, name, *v, quantity::particle_diameter_m); break;
        case 4: r.velocity.x = checked(p, file_, number, name, *v, Range::closed(-1e3, 1e3)); break;
        case 5: r.velocity.y = checked(p, file_, number, name, *v, Range::closed(-1e3, 1e3)); break;
        case 6: r.velocity.z = checked(p, file_, number, name, *v, Range::closed(-1e3, 1e3)); break;
        case 7: r.temperature_K = checked(p, file_, number, name, *v, quantity::temperature_K); break;
        default: r.moisture_dry_basis = checked(p, file_, number, name, *v, Range::closed(0.0, 1e3)); break;
      }
    }
    rows_.push_back(r);
  }
  if (rows_.empty()) p.fail("file", fmt::format("{} holds no particles", file_));
}

void FromFile::check_walls(const std::vector<std::unique_ptr<walls::Wall>>& walls) const {
  for (const auto& r : rows_)
    if (const auto* w = wall_outside(walls, r.position))
      refuse_outside(where_, fmt::format("[[insertion]] file {}: the particle of line {} is", file_, r.line), *w,
                     r.position);
}

std::vector<std::size_t> FromFile::insert(dem::DemSystem& dem, double t, double dt) {
  if (done_ || t + dt < at_s_) return {};
  done_ = true;
  std::vector<std::size_t> added;
  for (const auto& r : rows_) {
    const double m = sphere_mass(density_, r.diameter_m);
    added.push_back(dem.add({r.position, r.velocity, start_.omega, 0.5 * r.diameter_m, m, r.temperature_K}));
    inserted_kg_ += m;
  }
  return added;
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
    {"file", "the particles of a text file, where it puts them (a settled bed), all at time_s",
     "file (CSV with a header: x_m, y_m, z_m and optionally diameter_m, vx_m_per_s, vy_m_per_s, vz_m_per_s, "
     "temperature_K, moisture_dry_basis; a column left out takes the key of the same meaning); diameter_m; "
     "time_s (0); velocity_m_per_s; angular_velocity_rad_per_s; temperature_K; moisture_dry_basis",
     "type = \"file\"\nfile = \"bed.csv\"\ndiameter_m = 0.06",
     make<FromFile, Inserter>},
};
}  // namespace

std::span<const ModelEntry<Inserter>> insertion_types() { return kTypes; }

}  // namespace kiln::particles::insertion
