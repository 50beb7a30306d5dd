# Contact force models ([contact] model = ...): one file pair per model, one row in registry.cpp.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/linear_spring_dashpot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hertz_mindlin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/walton_hysteresis.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
# The pair loops call sqrt on non-negative arguments only: without errno handling GCC emits a bare
# sqrtsd (no branch to libm per contact).
set_source_files_properties(
  ${CMAKE_CURRENT_LIST_DIR}/linear_spring_dashpot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hertz_mindlin.cpp
  ${CMAKE_CURRENT_LIST_DIR}/walton_hysteresis.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
