# DEM engine: the integrator over the core's arrays with the chosen contact, contact-heat and wall
# models; snapshots of its state.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/dem_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_system.cpp
  ${CMAKE_CURRENT_LIST_DIR}/snapshot_writer.cpp)
