# The figures of cases/plots on hand-made run folders: inflow scenes, bands, titles, the Krischer curve.
add_test(NAME plots.figures COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.py ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(plots.figures PROPERTIES LABELS unit)
