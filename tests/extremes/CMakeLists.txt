# The extremes matrix (tests/extremes/extremes.py, docs/study.md "Extremes matrix"): generated
# prescribed-gas scenes across every setting's range. A representative subset in the default suite,
# the whole matrix under the label extremes only (ctest -L '^extremes$', about 11 min): it is not in
# `./kiln test` nor in CI's `-L slow` while three of its 441 cases are open bugs (docs/extremes_outcome.md).
set(extremes ${CMAKE_CURRENT_SOURCE_DIR}/extremes.py)
add_test(NAME extremes.subset
         COMMAND /usr/bin/python3 -W ignore::DeprecationWarning ${extremes} --build ${CMAKE_BINARY_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/subset --level subset --jobs 2
                 --table ${CMAKE_CURRENT_BINARY_DIR}/subset.md)
set_tests_properties(extremes.subset PROPERTIES LABELS "unit;extremes_subset" TIMEOUT 600)
add_test(NAME extremes.full
         COMMAND /usr/bin/python3 -W ignore::DeprecationWarning ${extremes} --build ${CMAKE_BINARY_DIR}
                 --work ${CMAKE_CURRENT_BINARY_DIR}/full --level full --jobs 2
                 --table ${CMAKE_CURRENT_BINARY_DIR}/full.md)
set_tests_properties(extremes.full PROPERTIES LABELS "extremes" TIMEOUT 7200)
