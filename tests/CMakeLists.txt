# Cross-component tests: architecture rules, documentation checks, coupled runs.
add_test(NAME architecture.layering
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layering.py ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.layering PROPERTIES LABELS unit)
