// Cost per cell-step of each turbulence closure against the laminar solver on the same mesh: a
// lid-driven cavity at Re = 1e4 (lid 1 m/s, nu = 1e-4), N x N x 1 cells, time step h (lid Courant 1),
// walls on four sides (so the wall functions work), the numerics of the fluid tests' cavity.
//
//   bench_fluid_turbulence [--sizes 128 256] [--steps 20] [--warmup 10] [--reps 5] [--energy]
//
// --energy also solves the gas energy and vapour equations (a dryer's gas), for every row.
// Each run builds the solver, takes `warmup` steps, then times `steps` steps (process CPU time,
// std::clock: all threads). Prints per model and grid the median and best of `reps` runs in ns per
// cell-step and their ratio to the laminar median and best. Threads: OMP_NUM_THREADS.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <string>
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "solver/fluid_solver.hpp"
#include "support/cases.hpp"

namespace {

// the cavity of the fluid tests (fluid/tests/support/cases.hpp) with the closure's table after it
std::string scene(int n, const std::string& turbulence, bool energy) {
  std::string s = kiln::fluid::testing::cavity_scene(n, 1e4, 1.0, 1.0 / n) + "\n" + turbulence + "\n";
  if (energy) s.replace(s.find("energy = false\nvapour = false"), 29, "energy = true\nvapour = true");
  return s;
}

double ns_per_cell_step(int n, const std::string& turbulence, bool energy, int warmup, int steps) {
  kiln::fluid::FluidSolver s(kiln::SceneFile::parse(scene(n, turbulence, energy)));
  const double dt = 1.0 / n;
  s.advance(0.0, warmup * dt);
  const std::clock_t c0 = std::clock();
  s.advance(s.time(), steps * dt);
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return 1e9 * cpu / (static_cast<double>(steps) * n * n);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> sizes{128, 256};
  int steps = 20, warmup = 10, reps = 5;
  bool energy = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--warmup") && i + 1 < argc) warmup = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--energy")) energy = true;
    else if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      for (int j = i + 1; j < argc; ++j, ++i) {
        const std::string value = argv[j];
        if (value.empty() || value[0] == '-') break;
        sizes.push_back(std::stoi(value));
      }
    }
  }
  spdlog::set_level(spdlog::level::warn);
  const std::vector<std::pair<std::string, std::string>> models{
      {"laminar", ""},
      {"constant_eddy_viscosity", "[fluid.turbulence]\nmodel = \"constant_eddy_viscosity\"\neddy_viscosity_Pa_s = 1e-4"},
      {"k_epsilon", "[fluid.turbulence]\nmodel = \"k_epsilon\"\ninlet_intensity = 0.05\ninitial_k_m2_s2 = 1e-3\ninitial_epsilon_m2_s3 = 1e-3"},
      {"realizable_k_epsilon",
       "[fluid.turbulence]\nmodel = \"realizable_k_epsilon\"\ninitial_k_m2_s2 = 1e-3\ninitial_epsilon_m2_s3 = 1e-3"},
      {"k_omega_sst", "[fluid.turbulence]\nmodel = \"k_omega_sst\"\ninitial_k_m2_s2 = 1e-3\ninitial_omega_1_s = 11.0"}};
  std::printf("# cavity Re 1e4, dt = h, %s, %d threads, %d timed steps after %d warm-up, %d runs each (CPU time)\n",
              energy ? "flow + energy + vapour" : "flow only", omp_get_max_threads(), steps, warmup, reps);
  std::printf("| grid | model | median ns/cell-step | best ns/cell-step | median / laminar | best / laminar |\n|---|---|---|---|---|---|\n");
  for (const int n : sizes) {
    double lam_median = 0.0, lam_best = 0.0;
    for (const auto& [name, table] : models) {
      std::vector<double> t;
      for (int r = 0; r < reps; ++r) t.push_back(ns_per_cell_step(n, table, energy, warmup, steps));
      if (t.empty()) continue;
      std::sort(t.begin(), t.end());
      const double median = t[t.size() / 2], best = t.front();
      if (name == "laminar") {
        lam_median = median;
        lam_best = best;
      }
      std::printf("| %d^2 | %s | %.1f | %.1f | %.2f | %.2f |\n", n, name.c_str(), median, best, median / lam_median,
                  best / lam_best);
      std::fflush(stdout);
    }
  }
  return 0;
}
