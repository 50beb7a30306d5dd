# kiln_fluid: the gas phase (volume-averaged Navier-Stokes, gas energy and water vapour on a
# Cartesian finite-volume grid), standalone or coupled through the bridge. kiln-fluid is a thin
# executable on top of it.
add_library(kiln_fluid STATIC
  src/grid/grid.cpp
  src/grid/shapes.cpp
  src/boundaries/boundaries.cpp
  src/equations/face_kinds.cpp
  src/equations/momentum.cpp
  src/equations/projection.cpp
  src/equations/limiters.cpp
  src/equations/scalar_transport.cpp
  src/linear_solvers/stencil.cpp
  src/linear_solvers/multigrid.cpp
  src/gas_properties/gas_models.cpp
  src/turbulence/registry.cpp
  src/turbulence/k_epsilon.cpp
  src/turbulence/wall_functions.cpp
  src/turbulence/two_equation_support.cpp
  src/turbulence/k_omega_sst.cpp
  src/sources/registry.cpp
  src/sources/prescribed.cpp
  src/solver/settings.cpp
  src/solver/model_catalogue.cpp
  src/solver/fluid_solver.cpp
  src/solver/build_from_scene.cpp
  src/solver/step_sequence.cpp
  src/solver/properties.cpp
  src/solver/balance_books.cpp
  src/solver/state_checks.cpp
  src/solver/restart_state.cpp
  src/output/field_writer.cpp
  src/output/run.cpp
  src/coupling/exchange.cpp
  src/coupling/coupled_balance.cpp
  src/coupling/coupled_outputs.cpp
  src/coupling/fluid_restart.cpp
  src/coupling/coupled_run.cpp)
add_library(kiln::fluid ALIAS kiln_fluid)
target_include_directories(kiln_fluid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(kiln_fluid PUBLIC kiln::common kiln::bridge_scene Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE kiln_warnings)

add_executable(kiln-fluid app/main.cpp)
target_link_libraries(kiln-fluid PRIVATE kiln::fluid CLI11::CLI11 kiln_warnings)

if(KILN_BUILD_TESTS)
  set(fluid_test_sources
    tests/support/cavity.cpp
    tests/linear_solvers/multigrid_test.cpp
    tests/equations/cavity_test.cpp
    tests/equations/channel_flow_test.cpp
    tests/equations/scalar_transport_test.cpp
    tests/sources/packed_bed_test.cpp
    tests/sources/bed_drag_test.cpp
    tests/solver/balance_test.cpp
    tests/solver/extremes_test.cpp
    tests/solver/model_range_test.cpp
    tests/solver/scene_errors_test.cpp
    tests/solver/coupling_api_test.cpp
    tests/solver/inlet_schedule_test.cpp
    tests/output/run_test.cpp
    tests/coupling/exchange_test.cpp
    tests/grid/grid_test.cpp
    tests/boundaries/boundaries_test.cpp
    tests/gas_properties/gas_models_test.cpp
    tests/turbulence/eddy_viscosity_test.cpp
    tests/turbulence/turbulent_diffusion_test.cpp
    tests/turbulence/k_epsilon_channel_test.cpp
    tests/turbulence/k_epsilon_extremes_test.cpp
    tests/turbulence/k_omega_sst_channel_test.cpp

    tests/support/heated_cavity.cpp
    tests/equations/natural_convection_test.cpp
    tests/solver/variable_density_test.cpp)
  kiln_add_tests(fluid_tests SOURCES ${fluid_test_sources} LIBS kiln::fluid)
  target_include_directories(fluid_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  # Coupled runs: kiln-fluid (in-process and as a process) and the plug-flow example against
  # scripted controllers over real sockets.
  kiln_add_tests(fluid_coupled_tests
    SOURCES tests/support/scripted_controller.cpp tests/coupling/coupled_run_test.cpp
            tests/coupling/coupled_process_test.cpp
    LIBS kiln::fluid LABELS integration)
  target_include_directories(fluid_coupled_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_compile_definitions(fluid_coupled_tests PRIVATE KILN_FLUID_EXE="$<TARGET_FILE:kiln-fluid>"
    KILN_PLUG_FLOW="${PROJECT_SOURCE_DIR}/examples/plug_flow_fluid/plug_flow.py"
    KILN_BRIDGE_PYTHON="${PROJECT_SOURCE_DIR}/bridge/python")
  add_dependencies(fluid_coupled_tests kiln-fluid)
  # the 128 x 128 Ghia comparisons take minutes on a shared machine: label them slow
  kiln_add_tests(fluid_slow_tests SOURCES tests/equations/cavity_slow_test.cpp tests/support/cavity.cpp
                 tests/equations/natural_convection_slow_test.cpp tests/support/heated_cavity.cpp
                 LIBS kiln::fluid LABELS slow)
  target_include_directories(fluid_slow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests)
endif()
