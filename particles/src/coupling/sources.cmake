# Particle-to-cell coupling: locating particles among the fluid's cells, mapping weights,
# window-average sources and the fields the particle side exchanges.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/block_locator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cloud_locator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/window_coupling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/exchange_fields.cpp)
