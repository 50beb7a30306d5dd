# The reduced pneumatic line (cases/pneumatic_pipe) run through the runner with the Python plug-flow
# fluid, 3 mm and 1 mm pellets, checked against the closed-form two-stream oracle (oracle.py); 6.5 min
# on a loaded 2-core machine (mostly the 1 mm scene), hence also label slow.
add_test(NAME scenes.pneumatic_pipe_small_plug_flow
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_pipe_oracle.py --build ${PROJECT_BINARY_DIR}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/runs)
set_tests_properties(scenes.pneumatic_pipe_small_plug_flow PROPERTIES LABELS "integration;slow" TIMEOUT 1800
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
# Every scene of the case passes both processes' scene checks (the plug-flow ones: kiln-particles;
# plug_flow.py --check validates its own table).
foreach(scene scene scene_1mm scene_small scene_small_1mm scene_small_plug scene_small_plug_1mm)
  add_test(NAME scenes.pneumatic_pipe.check.${scene}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cases/runner/kiln_run.py --build ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/cases/pneumatic_pipe/${scene}.toml --check)
  set_tests_properties(scenes.pneumatic_pipe.check.${scene} PROPERTIES LABELS unit)
endforeach()
foreach(scene scene_small_plug scene_small_plug_1mm)
  add_test(NAME scenes.pneumatic_pipe.plug_flow_check.${scene}
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/examples/plug_flow_fluid/plug_flow.py
                   ${PROJECT_SOURCE_DIR}/cases/pneumatic_pipe/${scene}.toml --check --out ${CMAKE_CURRENT_BINARY_DIR}/check)
  set_tests_properties(scenes.pneumatic_pipe.plug_flow_check.${scene} PROPERTIES LABELS unit)
endforeach()
