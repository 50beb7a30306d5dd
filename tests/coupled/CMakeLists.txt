# Coupled runs through the runner (cases/runner/kiln_run.py) with the real kiln-particles and
# kiln-fluid, and the runner's own pieces (cross-process ledger, run.xmf) on hand-made inputs.
set(coupled_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(coupled_work ${CMAKE_CURRENT_BINARY_DIR})
set(coupled_env OMP_WAIT_POLICY=PASSIVE OMP_NUM_THREADS=1)

add_test(NAME coupled.runner.ledger_check COMMAND /usr/bin/python3 -m unittest -v test_coupled_ledger
         WORKING_DIRECTORY ${coupled_dir})
add_test(NAME coupled.runner.run_xdmf COMMAND /usr/bin/python3 -m unittest -v test_run_xdmf
         WORKING_DIRECTORY ${coupled_dir})
add_test(NAME coupled.runner.openmp_spins COMMAND /usr/bin/python3 -m unittest -v test_openmp_spins
         WORKING_DIRECTORY ${coupled_dir})
set_tests_properties(coupled.runner.ledger_check coupled.runner.run_xdmf coupled.runner.openmp_spins PROPERTIES LABELS unit)

# cases/single_particle_coupled against the prescribed-gas oracle (cases/single_particle).
set(sp /usr/bin/python3 ${coupled_dir}/single_particle.py ${CMAKE_BINARY_DIR} ${coupled_work}/single_particle)
add_test(NAME coupled.single_particle.run COMMAND ${sp} run)
add_test(NAME coupled.single_particle.prescribed COMMAND ${sp} prescribed)
add_test(NAME coupled.single_particle.vs_prescribed COMMAND ${sp} compare)
add_test(NAME coupled.single_particle.outputs COMMAND ${sp} outputs)
add_test(NAME coupled.single_particle.parallel_in_transit COMMAND ${sp} parallel)
set_tests_properties(coupled.single_particle.run PROPERTIES FIXTURES_SETUP coupled_spc)
set_tests_properties(coupled.single_particle.prescribed PROPERTIES FIXTURES_SETUP coupled_sp)
set_tests_properties(coupled.single_particle.vs_prescribed PROPERTIES FIXTURES_REQUIRED "coupled_spc;coupled_sp")
set_tests_properties(coupled.single_particle.outputs PROPERTIES FIXTURES_REQUIRED coupled_spc)

# Hot dry air through a deep wet bed leaves at its adiabatic-saturation temperature (first law, IAPWS-95).
add_test(NAME coupled.adiabatic_saturation
         COMMAND /usr/bin/python3 ${coupled_dir}/adiabatic_saturation/check.py ${CMAKE_BINARY_DIR} ${coupled_work})
set_tests_properties(coupled.adiabatic_saturation PROPERTIES LABELS integration TIMEOUT 300 ENVIRONMENT "${coupled_env}")

# A run ended half-way: each process killed, each process stopped (SIGSTOP), and Ctrl-C.
foreach(case kill-fluid kill-particles interrupt stop-fluid stop-particles)
  add_test(NAME coupled.runner.${case}
           COMMAND /usr/bin/python3 ${coupled_dir}/test_failures.py ${CMAKE_BINARY_DIR} ${coupled_work}/failures ${case})
  set_tests_properties(coupled.runner.${case} PROPERTIES TIMEOUT 120)
endforeach()

# Both processes started by hand over tcp, each in its own folder (as on two machines).
add_test(NAME coupled.by_hand_tcp COMMAND /usr/bin/python3 ${coupled_dir}/by_hand_tcp.py ${CMAKE_BINARY_DIR}
                                          ${coupled_work}/by_hand_tcp)

set_tests_properties(coupled.single_particle.run coupled.single_particle.prescribed coupled.single_particle.vs_prescribed
                     coupled.single_particle.outputs coupled.single_particle.parallel_in_transit coupled.runner.kill-fluid coupled.runner.kill-particles
                     coupled.runner.interrupt coupled.runner.stop-fluid coupled.runner.stop-particles coupled.by_hand_tcp
                     PROPERTIES LABELS integration ENVIRONMENT "${coupled_env}")

# A coupled run stopped half-way and continued in its folder (--continue) against an uninterrupted one.
foreach(case serial parallel dem signals mismatch)
  add_test(NAME coupled.runner.continue_${case}
           COMMAND /usr/bin/python3 ${coupled_dir}/test_continue.py ${CMAKE_BINARY_DIR} ${coupled_work}/continue ${case})
  set_tests_properties(coupled.runner.continue_${case} PROPERTIES LABELS integration TIMEOUT 180
                       ENVIRONMENT "${coupled_env}")
endforeach()

# Two runs into one folder: the second is refused at once with the first's pid; the first finishes intact.
add_test(NAME coupled.runner.shared_folder
         COMMAND /usr/bin/python3 ${coupled_dir}/test_shared_folder.py ${CMAKE_BINARY_DIR} ${coupled_work}/shared_folder)
set_tests_properties(coupled.runner.shared_folder PROPERTIES LABELS integration TIMEOUT 240
                     ENVIRONMENT "${coupled_env}")

# A full disk (a 2 MB tmpfs where mounting is allowed) and a read-only folder: every write is checked.
foreach(case full-coupled full-prescribed readonly)
  add_test(NAME coupled.runner.disk_${case}
           COMMAND /usr/bin/python3 ${coupled_dir}/test_disk_full.py ${CMAKE_BINARY_DIR} ${coupled_work}/disk ${case})
  set_tests_properties(coupled.runner.disk_${case} PROPERTIES LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77
                       ENVIRONMENT "${coupled_env}")
endforeach()

# ./kiln and the runner's command line: --version, run --help, solver args after '--', --continue refusals.
add_test(NAME coupled.runner.cli COMMAND /usr/bin/python3 ${coupled_dir}/test_cli.py ${CMAKE_BINARY_DIR} ${coupled_work}/cli)
set_tests_properties(coupled.runner.cli PROPERTIES LABELS integration TIMEOUT 300 ENVIRONMENT "${coupled_env}")

# A run refused at its start (a scene error on one side, the first window refused) leaves no outputs.
foreach(case scene-error first-window)
  add_test(NAME coupled.runner.refused_${case}
           COMMAND /usr/bin/python3 ${coupled_dir}/test_refused.py ${CMAKE_BINARY_DIR} ${coupled_work}/refused ${case})
  set_tests_properties(coupled.runner.refused_${case} PROPERTIES LABELS integration TIMEOUT 120
                       ENVIRONMENT "${coupled_env}")
endforeach()

# Impossible values from the peer and a fluid that runs away (issue 13): the real solvers against
# bridge/tests/faults/fault_peer.py; each stops within seconds naming field, cell and value.
foreach(case "gas:gas_temperature=nan" "gas:gas_velocity=inf" "gas:gas_temperature=1e5" "gas:gas_velocity=1e200"
             "gas:vapour_mass_fraction=1.5" "gas:gas_pressure=-1" "gas:gas_temperature=-50"
             "source:heat_source=nan" "source:solid_volume_fraction=1" "source:drag_coefficient=-1" "heat-runaway")
  string(REGEX REPLACE "[:=]" "_" name "${case}")
  add_test(NAME coupled.bad_values.${name}
           COMMAND /usr/bin/python3 ${coupled_dir}/test_bad_values.py ${CMAKE_BINARY_DIR} ${coupled_work}/bad_values ${case})
  set_tests_properties(coupled.bad_values.${name} PROPERTIES LABELS integration TIMEOUT 120 ENVIRONMENT "${coupled_env}")
endforeach()
