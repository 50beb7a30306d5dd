list(APPEND PARTICLES_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cell_locator_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window_coupling_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/coupling_settings_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fixed_positions_test.cpp)

# Coupled runs against an in-process fluid peer (threads, ipc sockets, a forked peer that dies).
kiln_add_tests(particles_coupled_tests SOURCES ${CMAKE_CURRENT_LIST_DIR}/coupled_run_test.cpp
               LIBS kiln::particles LABELS integration)
target_include_directories(particles_coupled_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
add_test(NAME particles.cli.check.coupled_fixed_bed COMMAND kiln-particles ${CMAKE_CURRENT_LIST_DIR}/coupled_fixed_bed.toml --check)
set_tests_properties(particles.cli.check.coupled_fixed_bed PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "offers writes \\[solid_volume_fraction, drag_coefficient, drag_momentum_explicit, heat_source, vapour_source, vapour_enthalpy_source\\]")
