# kiln study (cases/runner/kiln_study.py): the matrix, the reference, the metrics against an
# analytical oracle, failing settings, bad input (docs/study.md). One ctest per test class.
set(study_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(group ImplicitEulerStudy NamedReference FailingSetting StudyTable BadInput)
  add_test(NAME study.${group} COMMAND /usr/bin/python3 -W ignore::DeprecationWarning -m unittest -v test_study.${group}
           WORKING_DIRECTORY ${study_dir})
  set_tests_properties(study.${group} PROPERTIES LABELS unit
                       ENVIRONMENT "KILN_BUILD=${CMAKE_BINARY_DIR};KILN_TEST_WORK=${CMAKE_CURRENT_BINARY_DIR}/work/${group}")
endforeach()
