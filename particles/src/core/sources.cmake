# The DEM core every force model and the engine share: vectors, the periodic domain, the particle
# arrays (structure of arrays, coloured for threads), the neighbour grid and Verlet lists, and the
# force context a contact or wall model is handed. Nothing here knows a model.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/coloured_array.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particle_arrays.cpp
  ${CMAKE_CURRENT_LIST_DIR}/neighbour_list.cpp
  ${CMAKE_CURRENT_LIST_DIR}/force_context.cpp)
