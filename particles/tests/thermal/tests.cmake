list(APPEND PARTICLES_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/lumped_heating_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wet_bulb_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/receding_core_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/droplet_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/balance_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/extremes_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/range_warnings_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/held_arrays_test.cpp)
