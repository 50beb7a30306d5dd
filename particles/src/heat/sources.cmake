# Gas-particle heat and mass transfer correlations (Nu and, by analogy, Sh).
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/ranz_marshall.cpp
  ${CMAKE_CURRENT_LIST_DIR}/li_mason.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gunn.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
