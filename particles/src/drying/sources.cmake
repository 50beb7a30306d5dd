# Drying models (per-particle evaporation rate) and their registry.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/drying_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/constant_rate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/receding_core.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
