# Walls ([[walls]] type = ...): planes, boxes, cylinders, rotating drums, STL meshes.
target_sources(kiln_particles PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plane_walls.cpp
  ${CMAKE_CURRENT_LIST_DIR}/cylinder_wall.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mesh_wall.cpp
  ${CMAKE_CURRENT_LIST_DIR}/registry.cpp)
