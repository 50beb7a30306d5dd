# The per-particle heat and moisture core (state, balance, window constants).
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/material.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thermal_models.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thermal_batch.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window_constants.cpp
  ${CMAKE_CURRENT_LIST_DIR}/range_warnings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thermal_core.cpp)
