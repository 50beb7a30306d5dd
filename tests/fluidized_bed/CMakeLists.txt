# The reduced fluidised bed (cases/fluidized_bed/scene_small.toml) through both processes, checked
# against Ergun, the bed weight per area, the books and the bed expansion (test_fluidized_bed.py).
add_test(NAME scenes.fluidized_bed_small
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_fluidized_bed.py --build ${PROJECT_BINARY_DIR}
                 --scene ${PROJECT_SOURCE_DIR}/cases/fluidized_bed/scene_small.toml --out ${CMAKE_CURRENT_BINARY_DIR}/run)
set_tests_properties(scenes.fluidized_bed_small PROPERTIES LABELS "integration;slow" TIMEOUT 3600
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# Both scenes (full size and reduced) pass both processes' scene checks.
foreach(scene scene scene_small)
  add_test(NAME scenes.fluidized_bed.check.${scene}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/runner/kiln_run.py --build ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/cases/fluidized_bed/${scene}.toml --check)
  set_tests_properties(scenes.fluidized_bed.check.${scene} PROPERTIES LABELS unit)
endforeach()
