// Throughput of kiln's DEM on the settled LIGGGHTS peer bed (../shared/bench/liggghts): 18,000
// spheres of 6 mm, Hertz with tangential history and constant directional rolling torque (cdt),
// walls at x = 0, x = W, z = 0, periodic in y, dt = 2e-5 s, skin 1 mm - the inputs of bench.in and
// common_materials.in. Starts from the particles LIGGGHTS settled (bed.dump, from dump_bed.in).
//
//   dem_bed_bench --bed bed.dump [--threads 1] [--steps 5000] [--warmup 200] [--scale 1.0] [--rolling cdt|none]
//                 [--cohesion none|liquid_bridge_mikami|liquid_bridge_willett] [--liquid fixed|surface_water]
//                 [--liquid-percent 0.1] [--viscosity 1.002e-3]
//
// --bed lattice builds the same 18,000 spheres (6 mm, 1000 kg/m3) on a touching simple-cubic lattice
// (100 x 4 x 45) instead, when LIGGGHTS' settled bed is not at hand. --cohesion adds liquid bridges
// (theta 30 deg, water) of liquid_percent % of the particle volume: a fixed volume, or the same
// amount given to every particle as surface water (bridges share it).
//
// --scale f cuts (f < 1) or tiles (f > 1) the bed along x, keeping its depth and density, so the
// particle count grows with f at constant environment per particle (scaling runs). Tiles are exact
// copies, each between its own pair of walls (as in the original box); a cut keeps the particles
// that lie wholly inside the narrower box (its new side face relaxes a little during --warmup).
// Prints one line of key=value figures; it asserts nothing.
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "cohesion/registry.hpp"
#include "contact/registry.hpp"
#include "dem/dem_system.hpp"
#include "kiln/scene/scene_file.hpp"
#include "walls/plane_walls.hpp"

namespace dem = kiln::particles::dem;

namespace {

struct BedParticle {
  dem::Vec3 x, v, w;
  double r = 0, m = 0;
};

std::vector<BedParticle> read_dump(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file + " (run bench/dem/stage_liggghts.sh first)");
  std::string line;
  while (std::getline(in, line) && line.rfind("ITEM: ATOMS", 0) != 0) {}
  std::vector<BedParticle> bed;
  long id = 0;
  BedParticle p;
  while (in >> id >> p.x.x >> p.x.y >> p.x.z >> p.r >> p.m >> p.v.x >> p.v.y >> p.v.z >> p.w.x >> p.w.y >> p.w.z)
    bed.push_back(p);
  if (bed.empty()) throw std::runtime_error("no particles in " + file);
  return bed;
}

// 18,000 spheres of the peer bed (r = 3 mm, rho = 1000 kg/m3) on a simple-cubic lattice, touching.
std::vector<BedParticle> lattice_bed() {
  const double r = 0.003, m = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r, a = 2 * r * (1 - 1e-6);
  std::vector<BedParticle> bed;
  for (int k = 0; k < 45; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 100; ++i) {
        BedParticle p;
        p.x = {r + i * a, r + j * 0.006, r * (1 - 1e-6) + k * a};
        p.r = r;
        p.m = m;
        bed.push_back(p);
      }
  return bed;
}

std::string arg(int argc, char** argv, const std::string& key, const std::string& fallback) {
  for (int i = 1; i + 1 < argc; ++i)
    if (argv[i] == key) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);  // figures go to stdout, nothing else
  try {
    const std::string bed_file = arg(argc, argv, "--bed", "bed.dump");
    const auto bed = bed_file == "lattice" ? lattice_bed() : read_dump(bed_file);
    const std::string cohesion = arg(argc, argv, "--cohesion", "none");
    const std::string liquid = arg(argc, argv, "--liquid", "fixed");
    const double liquid_percent = std::stod(arg(argc, argv, "--liquid-percent", "0.1"));
    const std::string viscosity = arg(argc, argv, "--viscosity", "1.002e-3");
    const int threads = std::stoi(arg(argc, argv, "--threads", "1"));
    const int steps = std::stoi(arg(argc, argv, "--steps", "5000"));
    const int warmup = std::stoi(arg(argc, argv, "--warmup", "200"));
    const double scale = std::stod(arg(argc, argv, "--scale", "1.0"));
    const std::string rolling = arg(argc, argv, "--rolling", "cdt");
    const double width = 0.6 * scale;

    // The same contact parameters as common_materials.in, through the scene registry.
    const auto scene = kiln::SceneFile::parse(
        "[contact]\nmodel = \"hertz_mindlin\"\nyoungs_modulus_Pa = 1e7\npoisson_ratio = 0.25\n"
        "restitution = 0.8\nfriction = 0.4\nrolling_friction = " +
            std::string(rolling == "cdt" ? "0.05" : "0.0") + "\n",
        "bench.toml");
    auto contact = kiln::select<kiln::particles::contact::ContactModel>(
        kiln::particles::contact::contact_models(), "contact", scene.table("contact"));
    dem::DemSettings s;
    s.time_step_s = 2e-5;
    s.gravity = {0, 0, -9.81};
    s.skin_m = 0.001;
    s.domain.periodic = {false, true, false};
    s.domain.lo = {0, 0, 0};
    s.domain.hi = {width, 0.024, 1.2};
    std::vector<std::unique_ptr<kiln::particles::walls::Wall>> walls;
    walls.push_back(std::make_unique<kiln::particles::walls::PlaneWall>(dem::Vec3{0, 0, 0}, dem::Vec3{1, 0, 0}));
    walls.push_back(std::make_unique<kiln::particles::walls::PlaneWall>(dem::Vec3{width, 0, 0}, dem::Vec3{-1, 0, 0}));
    walls.push_back(std::make_unique<kiln::particles::walls::PlaneWall>(dem::Vec3{0, 0, 0}, dem::Vec3{0, 0, 1}));
    for (int seam = 1; seam < static_cast<int>(std::ceil(scale)); ++seam) {  // tile sides, facing both ways
      walls.push_back(std::make_unique<kiln::particles::walls::PlaneWall>(dem::Vec3{0.6 * seam, 0, 0}, dem::Vec3{-1, 0, 0}));
      walls.push_back(std::make_unique<kiln::particles::walls::PlaneWall>(dem::Vec3{0.6 * seam, 0, 0}, dem::Vec3{1, 0, 0}));
    }
    dem::DemSystem system(s, std::move(contact), std::move(walls));
    system.set_threads(threads);
    if (cohesion != "none") {
      const auto wet = kiln::SceneFile::parse(
          "[cohesion]\nmodel = \"" + cohesion + "\"\nliquid = \"" + liquid + "\"\ncontact_angle_rad = 0.5236\nliquid_viscosity_Pa_s = " + viscosity + "\n" +
              (liquid == "fixed" ? "liquid_volume_percent = " + std::to_string(liquid_percent) + "\n" : ""),
          "bench.toml");
      system.set_cohesion(kiln::select<kiln::particles::cohesion::CohesionModel>(
          kiln::particles::cohesion::cohesion_models(), "cohesion", wet.table("cohesion")));
    }
    const int tiles = static_cast<int>(std::ceil(scale));
    for (int t = 0; t < tiles; ++t)
      for (const auto& p : bed) {
        const double x = p.x.x + 0.6 * t;
        if (scale < 1 && x + p.r > width) continue;  // a cut keeps the particles wholly inside
        if (x >= width) continue;
        system.add({{x, p.x.y, p.x.z}, p.v, p.w, p.r, p.m});
      }
    if (cohesion != "none" && liquid == "surface_water")
      for (std::size_t i = 0; i < system.size(); ++i) {
        const double r = system.radius(i);
        system.set_surface_water(i, liquid_percent / 100.0 * 4.0 / 3.0 * M_PI * r * r * r * 998.2);
      }
    for (int k = 0; k < warmup; ++k) system.step();
    const auto rebuilds0 = system.rebuilds();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();  // process CPU time: less sensitive to a shared machine
    for (int k = 0; k < steps; ++k) system.step();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double n = static_cast<double>(system.size());
    double zmax = 0;
    for (std::size_t i = 0; i < system.size(); ++i) zmax = std::max(zmax, system.position(i).z);
    const auto& bridges = system.bridge_stats();
    std::printf("cohesion=%s liquid=%s pair_bridges=%lld wall_bridges=%lld ", cohesion.c_str(), liquid.c_str(),
                static_cast<long long>(bridges.pair_bridges), static_cast<long long>(bridges.wall_bridges));
    std::printf("code=kiln threads=%d particles=%zu steps=%d loop_s=%.4f ms_per_step=%.4f "
                "particle_steps_per_s=%.4e ns_per_particle_step=%.2f cpu_s=%.4f cpu_ns_per_particle_step=%.2f "
                "bytes_per_particle=%.0f contacts=%zu "
                "listed_pairs=%zu rebuilds=%lld ke_J=%.4e zmax_m=%.5f\n",
                threads, system.size(), steps, wall_s, 1e3 * wall_s / steps, n * steps / wall_s,
                1e9 * wall_s / (n * steps), cpu_s, 1e9 * cpu_s / (n * steps), system.bytes_per_particle(), system.contacts(), system.listed_pairs(),
                static_cast<long long>(system.rebuilds() - rebuilds0), system.kinetic_energy_J(), zmax);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dem_bed_bench: %s\n", e.what());
    return 1;
  }
}
