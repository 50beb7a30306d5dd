list(APPEND PARTICLES_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/liquid_bridge_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bridge_water_test.cpp)
