// Time per cell-step of the fluid solver on the lid-driven cavity (Re 100, lid Courant number 1)
// from 1.6e4 to 1.05e6 cells, 2-D (N x N x 1) and 3-D (N x N x N) blocks.
//
//   bench_fluid_scaling [--steps 20] [--warmup 10] [--3d] [--bicgstab] [--max-sweeps 20]
//
// Momentum Gauss-Seidel sweeps are capped (default 20, as a smoother-type solver in a PISO code
// would be); the steady state does not depend on it. Times are wall-clock and process CPU
// (std::clock, all threads): on a shared machine the CPU column is the steadier one.
//
// Each grid starts from rest, runs `warmup` steps (the first steps of an impulsive start need many
// more momentum sweeps), then times `steps` steps inside the process (no start-up, no output).
// Threads: OMP_NUM_THREADS. Prints one row per grid and the ratio to the smallest grid.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>
#include <string>
#include <vector>

#include "kiln/scene/scene_file.hpp"
#include "solver/fluid_solver.hpp"

namespace {

std::string scene(int n, int nz, const char* solver, int sweeps) {
  const double h = 1.0 / n;
  return fmt::format(R"(
[fluid]
energy = false
vapour = false
[fluid.grid]
size_m = [1.0, 1.0, {lz}]
cells = [{n}, {n}, {nz}]
[fluid.gas]
model = "constant"
density_kg_m3 = 1.0
viscosity_Pa_s = 0.01
[fluid.time]
time_step_s = {dt}
[fluid.numerics]
momentum_scheme = "central"
pressure_tolerance = 1e-6
momentum_tolerance = 1e-5
momentum_solver = "{solver}"
momentum_max_iterations = {sweeps}
[fluid.boundaries]
x_min = {{ type = "wall" }}
x_max = {{ type = "wall" }}
y_min = {{ type = "wall" }}
y_max = {{ type = "wall", velocity_m_s = [1.0, 0.0, 0.0] }}
z_min = {{ type = "{zt}" }}
z_max = {{ type = "{zt}" }}
)",
                     fmt::arg("n", n), fmt::arg("nz", nz), fmt::arg("lz", nz == 1 ? h : 1.0), fmt::arg("dt", h),
                     fmt::arg("zt", nz == 1 ? "symmetry" : "wall"), fmt::arg("solver", solver), fmt::arg("sweeps", sweeps));
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 20, warmup = 10;
  bool three_d = false;
  const char* solver = "gauss_seidel";
  int sweeps = 20;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) steps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--warmup") && i + 1 < argc) warmup = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--3d")) three_d = true;
    else if (!std::strcmp(argv[i], "--bicgstab")) solver = "bicgstab";
    else if (!std::strcmp(argv[i], "--max-sweeps") && i + 1 < argc) sweeps = std::atoi(argv[++i]);
  }
  spdlog::set_level(spdlog::level::warn);
  const std::vector<int> sizes = three_d ? std::vector<int>{24, 48, 64, 100} : std::vector<int>{128, 256, 512, 1024};
  std::printf("# lid-driven cavity Re 100, dt = h (lid Courant 1), %d threads, %d timed steps after %d warm-up\n",
              omp_get_max_threads(), steps, warmup);
  std::printf("| grid | cells | wall s per step | wall ns per cell-step | CPU ns per cell-step | CPU ratio to smallest "
              "| mean p iters | mean u sweeps |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  double first = 0.0;
  for (const int n : sizes) {
    const int nz = three_d ? n : 1;
    kiln::fluid::FluidSolver s(kiln::SceneFile::parse(scene(n, nz, solver, sweeps)));
    const double dt = 1.0 / n;
    s.advance(0.0, warmup * dt);
    long p_iters = 0, u_sweeps = 0;
    s.on_step([&](const kiln::fluid::StepRecord& r) {
      p_iters += r.pressure_iterations;
      u_sweeps += r.momentum_iterations;
    });
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    s.advance(s.time(), steps * dt);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cells = static_cast<double>(s.cells().cell_count());
    const double per = wall / (cells * steps) * 1e9;
    const double per_cpu = cpu / (cells * steps) * 1e9;
    if (first == 0.0) first = per_cpu;
    std::printf("| %d x %d x %d | %.3g | %.4g | %.1f | %.1f | %.2f | %.1f | %.1f |\n", n, n, nz, cells, wall / steps, per,
                per_cpu, per_cpu / first, static_cast<double>(p_iters) / steps, static_cast<double>(u_sweeps) / steps);
    std::fflush(stdout);
  }
  return 0;
}
