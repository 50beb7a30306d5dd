// Cost of the per-particle heat and moisture core per particle and coupling window.
//
//   bench_drying_throughput [particles=100000] [repeats=3]
//
// 100,000 wet porous beads (log-normal sizes around 3 mm) dry in air at 373 K with the receding-core
// model and CVODE at rtol 1e-6. For windows of 1e-3 s and 1e-1 s, on 1 and 2 threads and for several
// integrator batch sizes, it prints the wall time per particle per window: the median over `repeats`
// runs of 20 windows each, measured after 20 windows of warm-up (CVODE's start at order 1 with a
// tiny step is a one-off cost per run, also printed). Target (issue 2): <= 2 us per particle per
// 1e-3 s window on one core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <omp.h>
#include <random>
#include <vector>

#include "kiln/log/logging.hpp"
#include "kiln/scene/scene_file.hpp"
#include "thermal/thermal_core.hpp"

namespace {

using kiln::particles::GasSample;
using kiln::particles::ThermalCore;

std::string scene_text(std::size_t batch_size, const char* integrator) {
  return fmt::format(R"(
[material]
dry_density_kg_per_m3 = 1200.0
solid_heat_capacity_J_per_kgK = 900.0
porosity = 0.5
critical_moisture_dry_basis = 0.12
[heat_transfer]
model = "ranz_marshall"
[drying]
model = "receding_core"
crust_porosity = 0.5
crust_tortuosity = 3.0
[integrator]
{}
batch_size = {}
)",
                     integrator, batch_size);
}

ThermalCore make_core(std::size_t n, std::size_t batch_size, const char* integrator) {
  ThermalCore core(kiln::SceneFile::parse(scene_text(batch_size, integrator), "bench.toml"));
  std::mt19937_64 rng(7);
  std::lognormal_distribution<double> size(std::log(3e-3), 0.25);
  std::uniform_real_distribution<double> moisture(0.2, 0.4);
  for (std::size_t i = 0; i < n; ++i) core.append({std::clamp(size(rng), 1e-3, 8e-3), 293.15, moisture(rng)});
  return core;
}

double seconds_for(ThermalCore& core, std::vector<GasSample>& gas, double& t, double window, int windows) {
  const auto start = std::chrono::steady_clock::now();
  for (int w = 0; w < windows; ++w, t += window) core.advance(t, window, gas, {});
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Result {
  double startup_us, steady_us;
  long steps_per_window;
};

Result measure(std::size_t n, std::size_t batch, int threads, double window, int repeats, const char* integrator) {
  omp_set_num_threads(threads);
  std::vector<double> steady, startup;
  long steps = 0;
  for (int r = 0; r < repeats; ++r) {
    auto core = make_core(n, batch, integrator);
    GasSample g;
    g.temperature_K = 373.15;
    g.slip_speed_m_per_s = 1.0;
    std::vector<GasSample> gas(n, g);
    double t = 0;
    startup.push_back(seconds_for(core, gas, t, window, 20) / (20.0 * static_cast<double>(n)) * 1e6);
    const auto before = core.integration_stats().steps;
    steady.push_back(seconds_for(core, gas, t, window, 20) / (20.0 * static_cast<double>(n)) * 1e6);
    steps = (core.integration_stats().steps - before) / 20;
  }
  std::ranges::sort(steady);
  std::ranges::sort(startup);
  const auto batches = static_cast<long>((n + batch - 1) / batch);
  return {startup[startup.size() / 2], steady[steady.size() / 2], steps / std::max(1L, batches)};
}

}  // namespace

int main(int argc, char** argv) {
  kiln::log::setup("bench", "warn");
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  std::printf("drying core: %zu particles, receding core, medians of %d runs (us per particle per window)\n", n,
              repeats);
  std::printf("| integrator | window [s] | batch | threads | first 20 windows | next 20 windows | steps/window |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const char* cvode = "model = \"cvode\"\nrtol = 1e-6";
  for (double window : {1e-3, 1e-1}) {
    for (std::size_t batch : {std::size_t{1}, std::size_t{32}, std::size_t{128}, std::size_t{1024}}) {
      for (int threads : {1, 2}) {
        if (batch == 1 && window > 1e-3) continue;
        const auto r = measure(batch == 1 ? std::min<std::size_t>(n, 10000) : n, batch, threads, window, repeats, cvode);
        std::printf("| cvode rtol 1e-6 | %g | %zu | %d | %.3f | %.3f | %ld |\n", window, batch, threads, r.startup_us,
                    r.steady_us, r.steps_per_window);
        std::fflush(stdout);
      }
    }
  }
  for (const char* integrator : {"model = \"implicit_euler\"\nstep_s = 1e-3", "model = \"explicit_euler\"\nstep_s = 1e-3"}) {
    for (int threads : {1, 2}) {
      const auto r = measure(n, 128, threads, 1e-3, repeats, integrator);
      std::printf("| %s | 0.001 | 128 | %d | %.3f | %.3f | %ld |\n", integrator[9] == 'i' ? "implicit_euler 1e-3 s" : "explicit_euler 1e-3 s",
                  threads, r.startup_us, r.steady_us, r.steps_per_window);
    }
  }
  return 0;
}
