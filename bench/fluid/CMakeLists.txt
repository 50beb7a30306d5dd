# Fluid benchmarks (they print figures; none is a test):
#   bench_fluid_scaling      time per cell-step of the lid-driven cavity from 1.6e4 to 1e6 cells
#   cavity_vs_icofoam.py     side-by-side with OpenFOAM icoFoam (same mesh, time step, steps)
#   bench_fluid_turbulence   cost per cell-step of each turbulence closure against laminar
if(TARGET kiln::fluid)
  add_executable(bench_fluid_scaling scaling.cpp)
  target_link_libraries(bench_fluid_scaling PRIVATE kiln::fluid kiln_warnings)
  add_executable(bench_fluid_turbulence turbulence_cost.cpp)
  target_link_libraries(bench_fluid_turbulence PRIVATE kiln::fluid kiln_warnings)
  target_include_directories(bench_fluid_turbulence PRIVATE ${PROJECT_SOURCE_DIR}/fluid/tests)
endif()
