# The reduced coke-silo scene (cases/coke_silo/scene_small.toml) run through both processes and the
# bridge, then checked against physical oracles (cases/coke_silo/check_small.py): the books close
# across the two processes, the bed's drying rate has the seed's three periods, the bottom (dead)
# zone dries slower than the inlets' zone, and the outlet gas stays between the adiabatic-saturation
# temperature of the initial gas and the inlet temperature.
set(_silo_out ${CMAKE_CURRENT_BINARY_DIR}/coke_silo_small)
add_test(NAME coke_silo.small
         COMMAND sh -c "rm -rf '${_silo_out}' && OMP_WAIT_POLICY=passive /usr/bin/python3 '${PROJECT_SOURCE_DIR}/cases/runner/kiln_run.py' --build '${CMAKE_BINARY_DIR}' '${PROJECT_SOURCE_DIR}/cases/coke_silo/scene_small.toml' --out '${_silo_out}' --threads 1 > '${_silo_out}.log' 2>&1 || { tail -5 '${_silo_out}.log'; exit 1; }; /usr/bin/python3 '${PROJECT_SOURCE_DIR}/cases/coke_silo/check_small.py' '${_silo_out}'")
set_tests_properties(coke_silo.small PROPERTIES LABELS slow TIMEOUT 1800)

# The scene files are valid for both processes (fast).
foreach(scene scene scene_small)
  add_test(NAME coke_silo.check.${scene}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/runner/kiln_run.py --build ${CMAKE_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/cases/coke_silo/${scene}.toml --check)
  set_tests_properties(coke_silo.check.${scene} PROPERTIES LABELS unit)
endforeach()
