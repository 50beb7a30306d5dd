#include "runs/coupled_particles.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <random>
#include <spdlog/spdlog.h>
#include <sstream>
#include <stdexcept>

#include "coupling/cell_locator.hpp"
#include "core/scene_vectors.hpp"
#include "kiln/io/text_numbers.hpp"
#include "kiln/scene/quantities.hpp"
#include "runs/restart.hpp"
#include "runs/particle_batch.hpp"

namespace kiln::particles {

namespace {

// A line of a file as it may be shown in a message: what is not printable ASCII as '?'.
std::string printable(std::string text) {
  for (char& c : text)
    if (c < 0x20 || c > 0x7e) c = '?';
  return text;
}

// One "x,y,z" (or "x y z", ';' or tab separated) line per particle; lines starting with '#' and one
// header line before the numbers are skipped.
std::vector<Vec3> positions_from_text(const Params& p, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) p.fail("positions_file", fmt::format("cannot open {}", file.string()));
  std::vector<Vec3> x;
  std::string line;
  bool header_allowed = true;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::string spaced = line;
    for (char& c : spaced)
      if (c == ',' || c == ';' || c == '\t') c = ' ';
    const auto words = split_words(spaced);
    if (words.empty()) continue;
    std::vector<double> v;
    for (const auto& w : words)
      if (const auto n = parse_number(w)) v.push_back(*n);
    const bool numbers = v.size() == words.size();
    if (!numbers && header_allowed) {
      header_allowed = false;
      continue;
    }
    header_allowed = false;
    if (!numbers || v.size() != 3)
      p.fail("positions_file", fmt::format("{}: line {} ('{}') is not three numbers x, y, z", file.string(), number,
                                           printable(line.substr(0, 60))));
    x.push_back({v[0], v[1], v[2]});
  }
  return x;
}

// positions_file: the particle centres of a DEM restart file (.h5, e.g. a bed settled by a `dem`
// run) or of a text file with one "x,y,z" (or "x y z") line per particle (.csv; lines starting with
// '#' and a non-numeric header line are skipped). The file must hold exactly `count` particles.
std::vector<Vec3> positions_from_file(const Params& p, const std::filesystem::path& scene_dir, std::size_t count) {
  std::filesystem::path file = p.string("positions_file");
  if (file.is_relative()) file = scene_dir / file;
  std::vector<Vec3> x;
  if (file.extension() == ".h5") {
    dem::RestartExtras extras;
    dem::DemSystem::State s;
    try {
      s = dem::read_restart(file, extras);
    } catch (const std::exception& e) {
      p.fail("positions_file", fmt::format("cannot read the DEM restart file {}: {}", file.string(), e.what()));
    }
    // slot order is the DEM's internal order; the external order (insertion order) is ext[slot]
    x.resize(s.particles.size());
    for (std::size_t k = 0; k < s.particles.size(); ++k) {
      const auto e = static_cast<std::size_t>(s.particles.ext.empty() ? static_cast<std::int32_t>(k) : s.particles.ext[k]);
      if (e >= x.size()) p.fail("positions_file", fmt::format("{}: corrupt particle order", file.string()));
      x[e] = s.particles.position(k);
    }
  } else {
    x = positions_from_text(p, file);
  }
  if (x.size() != count)
    p.fail("positions_file", fmt::format("{} holds {} particles but [particles] count = {}", file.string(), x.size(), count));
  const Range place = quantity::coordinate_m;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!place.contains(x[i].x) || !place.contains(x[i].y) || !place.contains(x[i].z))
      p.fail("positions_file", fmt::format("{}: particle {} at ({:g}, {:g}, {:g}) m: {}", file.string(), i + 1, x[i].x,
                                           x[i].y, x[i].z,
                                           std::isfinite(x[i].x + x[i].y + x[i].z)
                                               ? "a coordinate is out of range; expected " + place.describe()
                                               : std::string("a coordinate is not finite")));
  return x;
}

// [particles] positions_m = [x1, y1, z1, x2, ...], positions_file, or region_min_m / region_max_m
// with placement "random" (uniform, seeded by [particles] seed) or "lattice" (the most cubic grid of
// at least `count` points filling the box, first `count` points in x-fastest order).
std::vector<Vec3> fixed_positions(const Params& p, const std::filesystem::path& scene_dir, std::size_t count) {
  std::vector<Vec3> x;
  if (p.has("positions_file")) {
    if (p.has("positions_m") || p.has("region_min_m"))
      p.fail("positions_file", "give one of positions_m, positions_file or region_min_m/region_max_m");
    return positions_from_file(p, scene_dir, count);
  }
  if (p.has("positions_m")) {
    if (p.has("region_min_m")) p.fail("positions_m", "give positions_m or region_min_m/region_max_m, not both");
    const auto v = p.numbers("positions_m", quantity::coordinate_m, 3 * count);
    for (std::size_t i = 0; i < count; ++i) x.push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    return x;
  }
  if (!p.has("region_min_m"))
    p.fail("positions_m", "a coupled run without [dem] places its particles: give positions_m = [x, y, z, ...] "
                          "(3 x count numbers), positions_file or region_min_m and region_max_m");
  const Vec3 lo = dem::point_of(p, "region_min_m"), hi = dem::point_of(p, "region_max_m");
  if (!(hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z)) p.fail("region_max_m", "must not be below region_min_m");
  const std::string placement = p.choice_or("placement", "random", {"random", "lattice"});
  const Vec3 size = hi - lo;
  if (placement == "random") {
    std::mt19937_64 rng(static_cast<std::uint64_t>(p.integer_or("seed", 1, Range::non_negative())) + 7919);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < count; ++i) x.push_back({lo.x + u(rng) * size.x, lo.y + u(rng) * size.y, lo.z + u(rng) * size.z});
    return x;
  }
  // Lattice: points per axis in proportion to the box's extent.
  const double extent[3] = {size.x, size.y, size.z};
  const double volume = std::max(size.x, 1e-300) * std::max(size.y, 1e-300) * std::max(size.z, 1e-300);
  std::size_t n[3];
  for (int a = 0; a < 3; ++a)
    n[a] = extent[a] > 0 ? std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(
                                                     extent[a] * std::cbrt(static_cast<double>(count) / volume))))
                         : 1;
  while (n[0] * n[1] * n[2] < count) ++n[0];
  for (std::size_t k = 0; k < n[2] && x.size() < count; ++k)
    for (std::size_t j = 0; j < n[1] && x.size() < count; ++j)
      for (std::size_t i = 0; i < n[0] && x.size() < count; ++i) {
        auto at = [](double l, double e, std::size_t idx, std::size_t m) { return l + e * (static_cast<double>(idx) + 0.5) / static_cast<double>(m); };
        x.push_back({at(lo.x, size.x, i, n[0]), at(lo.y, size.y, j, n[1]), at(lo.z, size.z, k, n[2])});
      }
  return x;
}

}  // namespace

std::vector<Zone> zones_from_scene(const SceneFile& scene) {
  std::vector<Zone> zones;
  if (!scene.has("zones")) return zones;
  for (const auto& z : scene.root().tables("zones")) {
    Zone zone{z.string("name"), dem::point_of(z, "min_m"), dem::point_of(z, "max_m")};
    if (!(zone.hi.x >= zone.lo.x && zone.hi.y >= zone.lo.y && zone.hi.z >= zone.lo.z))
      z.fail("max_m", "must not be below min_m");
    for (const auto& other : zones)
      if (other.name == zone.name) z.fail("name", fmt::format("zone '{}' is defined twice", zone.name));
    z.reject_unread_keys();
    zones.push_back(std::move(zone));
  }
  return zones;
}

std::optional<std::pair<Vec3, Vec3>> kiln_fluid_grid_box(const SceneFile& scene) {
  try {
    const auto fluid = scene.optional_table("fluid");
    const auto grid = fluid ? fluid->optional_table("grid") : std::nullopt;
    if (!grid) return std::nullopt;
    const Vec3 lo = dem::point_or(*grid, "origin_m", {});
    const auto size = grid->numbers("size_m", quantity::length_m, 3);
    return std::pair{lo, lo + Vec3{size[0], size[1], size[2]}};
  } catch (const SceneError&) {
    return std::nullopt;
  }
}

void CoupledParticles::check_inside(const SceneFile& scene, const Vec3& box_lo, const Vec3& box_hi,
                                    const std::string& whose) const {
  if (dem) return;
  const auto p = scene.table("particles");
  const Vec3 reach{max_radius_m_, max_radius_m_, max_radius_m_}, lo = box_lo - reach, hi = box_hi + reach;
  const char* key = p.has("positions_file") ? "positions_file" : p.has("positions_m") ? "positions_m" : "region_min_m";
  for (std::size_t i = 0; i < fixed_.size(); ++i) {
    const Vec3& x = fixed_[i];
    if (x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z) continue;
    p.fail(key, fmt::format("particle {} at ({:g}, {:g}, {:g}) m is outside {}, which span x {:g}..{:g}, y {:g}..{:g}, "
                            "z {:g}..{:g} m (the grid): a fixed particle must sit in the gas",
                            i + 1, x.x, x.y, x.z, whose, box_lo.x, box_hi.x, box_lo.y, box_hi.y, box_lo.z, box_hi.z));
  }
}

CoupledParticles CoupledParticles::from_scene(const SceneFile& scene, bool check_only) {
  CoupledParticles c;
  const bool thermal_models = scene.has("heat_transfer") || scene.has("drying") || scene.has("contact_heat");
  if (scene.has("dem")) {
    if (scene.has("particles"))
      scene.root().fail("particles", "[particles] places fixed particles; with [dem] the particles come from "
                                     "[[insertion]] (remove one of the two)");
    c.dem.emplace(dem::build_dem_scene(scene));
    if (thermal_models) c.thermal.emplace(scene);
    return c;
  }
  if (scene.has("contact_heat")) {
    c.static_model_ = dem::contact_heat_from_scene(scene, 0.0, 0.0);
    if (!c.static_model_->static_positions_allowed())
      scene.table("contact_heat").fail("model", "particles at fixed positions have no contact force: use a model that "
                                                "needs none (gas_gap with solid_contact = \"none\"), or add [dem]");
  }
  if (thermal_models || scene.has("material")) c.thermal.emplace(scene);
  const ParticleBatch batch(scene, moisture_keys(c.thermal ? &*c.thermal : nullptr));
  c.fixed_ = fixed_positions(scene.table("particles"), scene.directory(), batch.size());
  if (check_only) {  // the particles checked one at a time; the core stays empty
    c.max_radius_m_ = 0.5 * check_particles(scene, batch, c.thermal ? &*c.thermal : nullptr);
    return c;
  }
  batch.for_each([&](const ParticleSpec& s) {
    c.max_radius_m_ = std::max(c.max_radius_m_, 0.5 * s.diameter_m);
    if (c.thermal) append_particle(scene, *c.thermal, s);
    else c.fixed_diameter_.push_back(s.diameter_m);
  });
  if (c.static_model_) {
    std::vector<double> radius(c.thermal->diameter_m().begin(), c.thermal->diameter_m().end());
    for (double& r : radius) r *= 0.5;
    c.static_bed_ = std::make_unique<contact_heat::StaticBed>(c.fixed_, radius, dem::Domain{}, *c.static_model_);
    spdlog::info("contact heat of the fixed bed: {} neighbour pairs within the cut-off", c.static_bed_->listed_pairs());
  }
  return c;
}

void CoupledParticles::gather(std::vector<Vec3>& x, std::vector<Vec3>& v, std::vector<double>& d) const {
  const std::size_t n = size();
  x.resize(n);
  v.resize(n);
  d.resize(n);
  if (dem) {
    const auto& sys = *dem->system;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (count > coupling::parallel_min_particles)  // every DEM sub-step
    for (std::ptrdiff_t p = 0; p < count; ++p) {
      const auto i = static_cast<std::size_t>(p);
      x[i] = sys.position(i);
      v[i] = sys.velocity(i);
      d[i] = 2.0 * sys.radius(i);
    }
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = fixed_[i];
    v[i] = {};
    d[i] = thermal ? thermal->diameter_m()[i] : fixed_diameter_[i];
  }
}

void CoupledParticles::insert(double t, double dt, const std::function<void(std::size_t, std::size_t)>& added) {
  if (!dem) return;
  auto& sys = *dem->system;
  for (auto& ins : dem->inserters) {
    const auto a = ins->insert(sys, t, dt);
    if (a.empty()) continue;
    if (thermal)
      for (std::size_t k = 0; k < a.size(); ++k) {
        const std::size_t i = a[k];
        append_inserted(*thermal, {2 * sys.radius(i), sys.temperature(i), ins->moisture_dry_basis(k)},
                        ins->start().moisture_where);
        sys.set_mass_radius(i, thermal->mass_kg(i), 0.5 * thermal->diameter_m()[i]);
        if (sys.has_cohesion()) dem::set_bridge_liquid(sys, *thermal, i);
      }
    added(a.front(), a.size());
  }
}

double CoupledParticles::static_heat_W(std::span<const double> gas_temperature_K, std::vector<double>& heat_W) const {
  return static_bed_->heat_W(thermal->temperature_K(), heat_W, gas_temperature_K);
}

std::vector<double> CoupledParticles::fixed_xyz() const {
  std::vector<double> xyz;
  for (const Vec3& x : fixed_) xyz.insert(xyz.end(), {x.x, x.y, x.z});
  return xyz;
}

void CoupledParticles::restore_fixed(const std::vector<double>& xyz) {
  if (xyz.size() != 3 * fixed_.size())
    throw std::runtime_error(fmt::format("the restart file holds {} fixed particles, the scene places {}",
                                         xyz.size() / 3, fixed_.size()));
  for (std::size_t i = 0; i < fixed_.size(); ++i) fixed_[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
}

void CoupledParticles::sync_dem() {
  if (!dem || !thermal) return;
  auto& sys = *dem->system;
  const auto T = thermal->temperature_K();
  for (std::size_t i = 0; i < sys.size(); ++i) {
    sys.set_temperature(i, T[i]);
    sys.set_mass_radius(i, thermal->mass_kg(i), 0.5 * thermal->diameter_m()[i]);
    if (sys.has_cohesion()) dem::set_bridge_liquid(sys, *thermal, i);
  }
}

}  // namespace kiln::particles
