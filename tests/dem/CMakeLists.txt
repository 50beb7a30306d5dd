# DEM-only runs of kiln-particles as a user starts them: Ctrl-C mid-run, then continuing from the
# restart file the stop leaves behind.
add_test(NAME dem.interrupt_and_continue
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_dem_interrupt.py ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/interrupt)
set_tests_properties(dem.interrupt_and_continue PROPERTIES LABELS integration TIMEOUT 180
                     ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMP_NUM_THREADS=1")
