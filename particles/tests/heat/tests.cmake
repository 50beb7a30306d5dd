list(APPEND PARTICLES_TEST_SOURCES ${CMAKE_CURRENT_LIST_DIR}/transfer_correlations_test.cpp)
