# The bad-input corpus: every scene in this folder (manifest.toml) must be refused by `kiln_run.py --check`
# and by the run alike, with the manifest's exit status and one clear error line; no traceback, no
# signal, no hang, nothing accepted (run_corpus.py prints the tally per class).
add_test(NAME scene.bad_inputs
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.py ${CMAKE_BINARY_DIR} --jobs 2
                 --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(corpus_env "OMP_WAIT_POLICY=PASSIVE;OMP_NUM_THREADS=1")
if(KILN_SANITIZE)  # no address-space limit under ASan (run_corpus.py, limit_memory)
  list(APPEND corpus_env "KILN_CORPUS_NO_MEMORY_LIMIT=1" "ASAN_OPTIONS=allocator_may_return_null=1")
endif()
set_tests_properties(scene.bad_inputs PROPERTIES LABELS integration TIMEOUT 900 PROCESSORS 2
                     ENVIRONMENT "${corpus_env}")

# A check of the documented maximum, 5e7 particles, within 1 GiB (holding them takes 5 GB). Not in a
# sanitizer build: AddressSanitizer reserves terabytes of shadow memory, which no address-space limit admits.
if(NOT KILN_SANITIZE)
  add_test(NAME scene.check_5e7_particles_within_1GiB
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_large_batch.py ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/large)
  set_tests_properties(scene.check_5e7_particles_within_1GiB PROPERTIES LABELS integration TIMEOUT 900
                       ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OMP_NUM_THREADS=1")
endif()
