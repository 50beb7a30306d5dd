list(APPEND PARTICLES_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/prescribed_gas_run_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wall_heat_books_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ledger_scale_test.cpp)

# The command line as a user meets it.
add_test(NAME particles.cli.version COMMAND kiln-particles --version)
set_tests_properties(particles.cli.version PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "^kiln-particles [0-9]+\\.[0-9]+")
add_test(NAME particles.cli.help COMMAND kiln-particles --help)
set_tests_properties(particles.cli.help PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "Usage:.*--out.*--check")
foreach(case single_particle particle_batch)
  add_test(NAME particles.cli.check.${case} COMMAND kiln-particles ${PROJECT_SOURCE_DIR}/cases/${case}/scene.toml --check)
  set_tests_properties(particles.cli.check.${case} PROPERTIES LABELS unit)
endforeach()
add_test(NAME particles.cli.bad_scene_names_file_and_line
         COMMAND kiln-particles ${CMAKE_CURRENT_LIST_DIR}/bad_scene.toml --check)
set_tests_properties(particles.cli.bad_scene_names_file_and_line PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "bad_scene.toml:14: \\[material\\] porosity: value 1.5 is out of range; expected a number in \\[0, 1\\)")
