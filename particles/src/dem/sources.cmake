# DEM engine: particle arrays, neighbour grid and Verlet lists, integrator, output and restart.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/coloured_array.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particle_arrays.cpp
  ${CMAKE_CURRENT_LIST_DIR}/neighbour_list.cpp
  ${CMAKE_CURRENT_LIST_DIR}/force_context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_system.cpp)
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/snapshot_writer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/restart.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dem_scene.cpp)
