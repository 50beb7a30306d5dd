list(APPEND PARTICLES_TEST_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cell_locator_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window_coupling_test.cpp)
