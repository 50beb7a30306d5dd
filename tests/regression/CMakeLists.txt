# Regression guards: shipped scenes reproduce their committed expected outputs (label regression;
# validation against oracles lives in each component's tests).
function(kiln_regression name scene expected)
  add_test(NAME regression.${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_summary.py $<TARGET_FILE:kiln-particles>
                   ${PROJECT_SOURCE_DIR}/${scene} ${PROJECT_SOURCE_DIR}/${expected} ${CMAKE_CURRENT_BINARY_DIR}/${name})
  set_tests_properties(regression.${name} PROPERTIES LABELS regression ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()
kiln_regression(single_particle cases/single_particle/scene.toml cases/single_particle/expected/summary.csv)
kiln_regression(particle_batch_small cases/particle_batch/scene_small.toml cases/particle_batch/expected/summary_small.csv)
kiln_regression(single_particle_coupled cases/single_particle_coupled/scene.toml
                cases/single_particle_coupled/expected/summary.csv)
